add_library(neurohex_core
  robot.cpp
  validate.cpp
  atomic_file.cpp
  series_io.cpp
  config.cpp
  yaml_keys.cpp
  folder_lock.cpp)
target_include_directories(neurohex_core PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(neurohex_core PUBLIC fmt::fmt yaml-cpp)
