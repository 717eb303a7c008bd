# The installed package, not under the sanitizers (the example would link ASan-built static
# libraries without ASan, and the sanitizer build has no Python module):
# - install.example: cmake --install into a prefix inside the build tree, then the out-of-tree
#   example project examples/cpp configured, built and run against it;
# - install.deb: the Debian package (cpack -G DEB), its files and dependencies.
if(NOT NEUROHEX_SANITIZE)
  add_test(NAME install.example
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_example.sh ${CMAKE_BINARY_DIR}
            ${CMAKE_SOURCE_DIR} ${CMAKE_CXX_COMPILER} ${NEUROHEX_TEST_TMPDIR}/install-example)
  add_test(NAME install.deb
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_package.sh ${CMAKE_BINARY_DIR}
            ${NEUROHEX_TEST_TMPDIR}/install-deb)
  # Both install the build tree (each into its own folder); one at a time.
  set_tests_properties(install.example install.deb PROPERTIES TIMEOUT 600
                       RESOURCE_LOCK neurohex_install)
endif()
