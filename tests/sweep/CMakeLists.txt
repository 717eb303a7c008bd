neurohex_add_test(sweep_tests
  SOURCES test_spec.cpp test_runner.cpp
  LIBS neurohex_sweep nlohmann_json::nlohmann_json)
