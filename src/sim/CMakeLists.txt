add_library(neurohex_sim
  robot_params.cpp
  terrain.cpp
  sensors.cpp
  start.cpp
  mjcf.cpp
  model_loader.cpp
  world.cpp
  faults.cpp
  changes.cpp
  success.cpp
  course.cpp
  course_contact_filter.cpp
  scene_export.cpp
  world_state.cpp)
target_link_libraries(neurohex_sim PUBLIC neurohex_core mujoco::mujoco)
