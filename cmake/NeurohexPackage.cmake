# Install rules, the exported CMake package (find_package(neurohex)) and the Debian package
# (cpack -G DEB). Included by the top-level CMakeLists.txt after the layers are defined.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(NEUROHEX_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/neurohex")

# neurohex_export_layer(LAYER): the library neurohex_LAYER as neurohex::LAYER, in the build tree
# (an alias) and installed (static library + the exported target).
function(neurohex_export_layer layer)
  set(target neurohex_${layer})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${layer})
  add_library(neurohex::${layer} ALIAS ${target})
  install(TARGETS ${target} EXPORT neurohexTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
endfunction()

foreach(layer ${NEUROHEX_LAYERS})
  neurohex_export_layer(${layer})
endforeach()

# Every public header (include/neurohex/<layer>/*.hpp and robot.hpp).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/neurohex
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)
# The plot scripts of `neurohex reproduce` (share/neurohex/plots; report/paths.cpp).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scripts/plots/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/neurohex/plots COMPONENT runtime
        FILES_MATCHING PATTERN "*.py")

install(EXPORT neurohexTargets NAMESPACE neurohex:: DESTINATION ${NEUROHEX_CMAKE_INSTALL_DIR}
        COMPONENT dev)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/neurohexConfig.cmake.in
  ${PROJECT_BINARY_DIR}/neurohexConfig.cmake INSTALL_DESTINATION ${NEUROHEX_CMAKE_INSTALL_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/neurohexConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/neurohexConfig.cmake
              ${PROJECT_BINARY_DIR}/neurohexConfigVersion.cmake
        DESTINATION ${NEUROHEX_CMAKE_INSTALL_DIR} COMPONENT dev)

# ---- Debian package: `cpack -G DEB` in the build folder ----------------------------------
# One package with everything `cmake --install` puts under the prefix (binary, Python module,
# plot scripts, libraries, headers, CMake package), at the same prefix, so the Python module
# lands where Debian's python3 looks for that prefix.
set(CPACK_PACKAGE_NAME neurohex)
set(CPACK_PACKAGE_VENDOR "neurohex")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Simulated AMOS-II hexapod with CPG, reservoir forward models and reflexes (MuJoCo)")
set(CPACK_PACKAGE_CONTACT "neurohex maintainers <neurohex@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX "${CMAKE_INSTALL_PREFIX}")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# Run time: the shared libraries the binary and the Python module link (dpkg-shlibdeps) and
# the programs they call; build time of a user's project: the -dev packages the exported
# targets name.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "python3, python3-numpy, python3-matplotlib, ffmpeg, libmujoco-dev (>= 2.2.2), libqhull-dev, libeigen3-dev (>= 3.4), nlohmann-json3-dev (>= 3.10), libyaml-cpp-dev, libfmt-dev, libpng-dev, libegl-dev, libgl-dev")
include(CPack)
