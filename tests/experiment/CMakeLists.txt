neurohex_add_test(test_experiment
  SOURCES test_walking.cpp test_runner.cpp
  LIBS neurohex_experiment)
neurohex_add_test(test_cli_run
  SOURCES test_cli_run.cpp
  LIBS neurohex_experiment nlohmann_json::nlohmann_json)
add_dependencies(test_cli_run neurohex)
neurohex_add_test(test_limits
  SOURCES test_limits.cpp
  LIBS neurohex_experiment nlohmann_json::nlohmann_json)
add_dependencies(test_limits neurohex)
neurohex_add_test(test_reproduce
  SOURCES test_reproduce.cpp
  LIBS neurohex_experiment nlohmann_json::nlohmann_json)
add_dependencies(test_reproduce neurohex)
