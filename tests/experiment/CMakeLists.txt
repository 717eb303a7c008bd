neurohex_add_test(test_experiment
  SOURCES test_walking.cpp test_runner.cpp test_faults_run.cpp test_training.cpp test_weights_sensor_check.cpp test_course.cpp
  LIBS neurohex_experiment)
neurohex_add_test(test_agent_checkpoint
  SOURCES test_agent_checkpoint.cpp
  LIBS neurohex_experiment nlohmann_json::nlohmann_json)
neurohex_add_test(test_signals
  SOURCES test_signals.cpp
  LIBS neurohex_experiment)
neurohex_add_test(test_cli_run
  SOURCES test_cli_run.cpp
  LIBS neurohex_experiment nlohmann_json::nlohmann_json)
add_dependencies(test_cli_run neurohex)
neurohex_add_test(test_limits
  SOURCES test_limits.cpp
  LIBS neurohex_experiment nlohmann_json::nlohmann_json)
add_dependencies(test_limits neurohex)
neurohex_add_test(test_cli_adapt
  SOURCES test_cli_adapt.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli_adapt neurohex)
# 10⁵ control steps per terrain, each terrain its own CTest test (label soak).
add_executable(test_terrain_soak test_terrain_soak.cpp)
target_link_libraries(test_terrain_soak PRIVATE neurohex_experiment GTest::gtest GTest::gtest_main)
gtest_discover_tests(test_terrain_soak DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS soak
                     ENVIRONMENT "TMPDIR=${NEUROHEX_TEST_TMPDIR}")
# Golden summaries: a fixed set of short runs, a train, an fm eval and a coarse limits search
# must give the results stored in tests/golden/ (scripts/golden; `--update` regenerates them).
add_test(NAME test_golden
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/golden --cli $<TARGET_FILE:neurohex>
                 --data ${NEUROHEX_DATA_DIR})
set_tests_properties(test_golden PROPERTIES LABELS golden TIMEOUT 600
                     ENVIRONMENT "TMPDIR=${NEUROHEX_TEST_TMPDIR}")
