add_library(neurohex_sim
  robot_params.cpp
  terrain.cpp
  sensors.cpp
  start.cpp
  mjcf.cpp
  model_loader.cpp
  world.cpp
  faults.cpp
  success.cpp
  scene_export.cpp
  world_state.cpp)
target_include_directories(neurohex_sim PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(neurohex_sim PUBLIC neurohex_core mujoco::mujoco)
