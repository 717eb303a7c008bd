# The installed package: cmake --install into a prefix inside the build tree, then the
# out-of-tree example project examples/cpp configured, built and run against it.
# Not under the sanitizers: the example would link ASan-built static libraries without ASan.
if(NOT NEUROHEX_SANITIZE)
  add_test(NAME install.example
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_example.sh ${CMAKE_BINARY_DIR}
            ${CMAKE_SOURCE_DIR} ${CMAKE_CXX_COMPILER} ${NEUROHEX_TEST_TMPDIR}/install-example)
  set_tests_properties(install.example PROPERTIES TIMEOUT 600)
endif()
