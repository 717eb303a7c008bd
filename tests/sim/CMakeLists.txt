neurohex_add_test(test_sim
  SOURCES test_model.cpp test_world.cpp test_terrain.cpp
  LIBS neurohex_sim)
