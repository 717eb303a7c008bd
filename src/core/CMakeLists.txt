add_library(neurohex_core
  robot.cpp
  validate.cpp
  atomic_file.cpp
  series_io.cpp
  config.cpp
  yaml_keys.cpp
  folder_lock.cpp)
target_link_libraries(neurohex_core PUBLIC fmt::fmt yaml-cpp)
