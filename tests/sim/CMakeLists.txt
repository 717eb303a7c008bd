neurohex_add_test(test_sim
  SOURCES test_model.cpp test_world.cpp test_terrain.cpp test_faults.cpp test_mujoco_handlers.cpp
          test_course.cpp test_scene_export.cpp
  LIBS neurohex_sim)

neurohex_add_test(test_changes
  SOURCES test_changes.cpp
  LIBS neurohex_sim neurohex_control)
