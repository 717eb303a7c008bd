cmake_minimum_required(VERSION 3.25)
project(neurohex VERSION 0.1.0 LANGUAGES CXX)

# ---- options -------------------------------------------------------------------------------
option(NEUROHEX_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(NEUROHEX_BUILD_TESTS "Build the GoogleTest suite" ON)
option(NEUROHEX_BUILD_BENCH "Build the Google Benchmark programs" ON)
set(NEUROHEX_DATA_DIR "${CMAKE_SOURCE_DIR}/data"
    CACHE PATH "Folder with the real AMOS-II recordings (the env var NEUROHEX_DATA_DIR overrides it at run time)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Warnings are errors, everywhere in our own code.
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Werror)
if(NEUROHEX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- dependencies (all from Debian's packages; see scripts/setup) --------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(mujoco REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)
find_package(Threads REQUIRED)

# ---- layers (arrows of docs/architecture.md: nothing points back up) ------------------------
# Each layer is a library target neurohex_<layer> defined in src/<layer>/CMakeLists.txt, and
# neurohex::<layer> in the installed CMake package (cmake/NeurohexPackage.cmake).
set(NEUROHEX_LAYERS core reservoir cpg sim render control experiment report sweep)
foreach(layer ${NEUROHEX_LAYERS})
  add_subdirectory(src/${layer})
endforeach()
add_subdirectory(apps/neurohex)

# Python module (pybind11, Debian's /usr/bin/python3): python/CMakeLists.txt
option(NEUROHEX_PYTHON "Build the neurohex Python module" ON)
if(NEUROHEX_PYTHON AND EXISTS "${CMAKE_SOURCE_DIR}/python/CMakeLists.txt")
  add_subdirectory(python)
endif()

if(NEUROHEX_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
# libFuzzer targets (clang only): cmake -DCMAKE_CXX_COMPILER=clang++ -DNEUROHEX_FUZZ=ON
option(NEUROHEX_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
if(NEUROHEX_FUZZ AND EXISTS "${CMAKE_SOURCE_DIR}/fuzz/CMakeLists.txt")
  add_subdirectory(fuzz)
endif()
if(NEUROHEX_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# cmake --install (binary on PATH, Python module, libraries, headers, CMake package) and
# cpack -G DEB.
include(cmake/NeurohexPackage.cmake)
