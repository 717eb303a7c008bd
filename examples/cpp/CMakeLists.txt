# A project of your own that uses the installed neurohex libraries:
#   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=/usr/local   # the install prefix
#   cmake --build build-example && build-example/reservoir_series && build-example/controller_frames
cmake_minimum_required(VERSION 3.25)
project(neurohex_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(neurohex 0.1 REQUIRED)  # neurohex::reservoir, neurohex::cpg, neurohex::control, …

# An echo state network learning a time series of your own.
add_executable(reservoir_series reservoir_series.cpp)
target_link_libraries(reservoir_series PRIVATE neurohex::reservoir)

# The AMOS-II controller (CPG, forward models, reflexes, backbone) stepped on sensor frames of
# your own, e.g. from a real robot or another simulator.
add_executable(controller_frames controller_frames.cpp)
target_link_libraries(controller_frames PRIVATE neurohex::control)
