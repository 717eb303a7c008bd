neurohex_add_test(core_tests
  SOURCES test_series_io.cpp test_config.cpp test_atomic_file.cpp test_robot.cpp
          test_write_targets.cpp test_unique_keys.cpp test_folder_lock.cpp
  LIBS neurohex_core)
