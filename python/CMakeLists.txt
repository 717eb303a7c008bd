# The neurohex Python module (docs/python.md): a package `neurohex` made of python/neurohex/*.py
# and the pybind11 extension `neurohex._core`, built against Debian's /usr/bin/python3.
#
# Build tree: <build>/python/neurohex/ holds the package, so `PYTHONPATH=<build>/python` imports
# it. `cmake --install` copies it to Debian's dist-packages of that Python (below the prefix).

if(NEUROHEX_SANITIZE)
  # An ASan-instrumented extension would need libasan preloaded into python3.
  message(STATUS "neurohex Python module: skipped with NEUROHEX_SANITIZE")
  return()
endif()

set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG REQUIRED)

# The layers are static libraries linked into a shared object: they must be position
# independent (a property of those targets; costs nothing measurable on x86-64).
foreach(lib neurohex_core neurohex_reservoir neurohex_cpg neurohex_sim neurohex_render
            neurohex_control neurohex_experiment)
  if(NOT TARGET ${lib})
    message(FATAL_ERROR "neurohex Python module: needs the library target ${lib}")
  endif()
  set_property(TARGET ${lib} PROPERTY POSITION_INDEPENDENT_CODE ON)
endforeach()

set(NEUROHEX_PY_PACKAGE_DIR "${CMAKE_CURRENT_BINARY_DIR}/neurohex")

pybind11_add_module(neurohex_python MODULE NO_EXTRAS
  src/module.cpp
  src/convert.cpp
  src/bind_reservoir.cpp
  src/bind_cpg.cpp
  src/bind_controller.cpp
  src/env.cpp
  src/bind_env.cpp
  src/bind_mujoco.cpp
  src/state_codec.cpp
  src/env_state.cpp
  src/bind_state.cpp
  src/bench.cpp)
target_include_directories(neurohex_python PRIVATE src)
target_compile_definitions(neurohex_python PRIVATE NEUROHEX_VERSION="${PROJECT_VERSION}")
target_link_libraries(neurohex_python PRIVATE
  neurohex_core neurohex_reservoir neurohex_cpg neurohex_sim neurohex_render neurohex_control
  neurohex_experiment)
set_target_properties(neurohex_python PROPERTIES
  OUTPUT_NAME _core
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY "${NEUROHEX_PY_PACKAGE_DIR}")

# The pure-Python part of the package, copied next to the extension whenever a file changes.
set(NEUROHEX_PY_SOURCES neurohex/__init__.py neurohex/spaces.py neurohex/envs.py
                        neurohex/registration.py)
set(_neurohex_py_copies)
foreach(f ${NEUROHEX_PY_SOURCES})
  add_custom_command(OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/${f}"
    COMMAND ${CMAKE_COMMAND} -E copy_if_different
            "${CMAKE_CURRENT_SOURCE_DIR}/${f}" "${CMAKE_CURRENT_BINARY_DIR}/${f}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${f}")
  list(APPEND _neurohex_py_copies "${CMAKE_CURRENT_BINARY_DIR}/${f}")
endforeach()
add_custom_target(neurohex_python_sources ALL DEPENDS ${_neurohex_py_copies})
add_dependencies(neurohex_python neurohex_python_sources)

# Install: Debian's python3 reads <prefix>/lib/python3.X/dist-packages for prefix /usr/local,
# /usr/lib/python3/dist-packages for prefix /usr and ~/.local/lib/python3.X/site-packages (the
# user site) for prefix ~/.local. Another Python (a venv's, -DPython3_EXECUTABLE=...) installs
# into its own site-packages (sysconfig's platlib, an absolute path).
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c "import sys, sysconfig; print(sysconfig.get_path('platlib') + ';' + str(sys.prefix != sys.base_prefix))"
  OUTPUT_VARIABLE _neurohex_py_site OUTPUT_STRIP_TRAILING_WHITESPACE)
list(GET _neurohex_py_site 0 _neurohex_py_platlib)
list(GET _neurohex_py_site 1 _neurohex_py_in_venv)
set(_neurohex_py_version "${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}")
if(_neurohex_py_in_venv STREQUAL "True")
  set(_neurohex_py_default "${_neurohex_py_platlib}")
elseif(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(_neurohex_py_default "lib/python3/dist-packages")
elseif(CMAKE_INSTALL_PREFIX STREQUAL "$ENV{HOME}/.local")
  set(_neurohex_py_default "lib/python${_neurohex_py_version}/site-packages")
else()
  set(_neurohex_py_default "lib/python${_neurohex_py_version}/dist-packages")
endif()
set(NEUROHEX_PYTHON_INSTALL_DIR "${_neurohex_py_default}"
    CACHE STRING "Where cmake --install puts the neurohex package (relative to the prefix, or absolute)")
install(TARGETS neurohex_python LIBRARY DESTINATION "${NEUROHEX_PYTHON_INSTALL_DIR}/neurohex"
        COMPONENT python)
install(FILES ${NEUROHEX_PY_SOURCES} DESTINATION "${NEUROHEX_PYTHON_INSTALL_DIR}/neurohex"
        COMPONENT python)

# pytest suite (python/tests), part of ctest. The top-level enable_testing() comes after this
# directory, so testing is enabled here too.
if(NEUROHEX_BUILD_TESTS)
  enable_testing()
  add_test(NAME python_pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   "${CMAKE_CURRENT_SOURCE_DIR}/tests")
  set_tests_properties(python_pytest PROPERTIES
    TIMEOUT 300
    ENVIRONMENT
      "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1;NEUROHEX_CLI=$<TARGET_FILE:neurohex>;NEUROHEX_DEFAULT_DATA_DIR=${NEUROHEX_DATA_DIR};NEUROHEX_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endif()
