neurohex_add_test(sweep_tests
  SOURCES test_spec.cpp test_runner.cpp
  LIBS neurohex_sweep nlohmann_json::nlohmann_json)

# Kills the real CLI (train, run, sweep) with SIGKILL at seeded random moments.
neurohex_add_test(crash_safety_tests
  SOURCES test_crash_safety.cpp
  LIBS neurohex_sweep nlohmann_json::nlohmann_json)
add_dependencies(crash_safety_tests neurohex)
