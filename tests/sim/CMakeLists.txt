neurohex_add_test(test_sim
  SOURCES test_model.cpp test_world.cpp test_terrain.cpp test_faults.cpp
            test_scene_export.cpp
  LIBS neurohex_sim)
