# Runs every bad input of cases.yaml through the built neurohex (exit code, message, empty
# stdout, no crash) and checks that docs/bad-inputs.md names every case.
neurohex_add_test(test_bad_inputs
  SOURCES test_bad_inputs.cpp
  LIBS neurohex_core yaml-cpp nlohmann_json::nlohmann_json)
add_dependencies(test_bad_inputs neurohex)

# The generated config probe: every numeric key of the resolved run config set to huge,
# negative, zero, tiny and NaN values, each through a 3-step run under a time and memory limit
# (config_probe.py). Label `probe`: scripts/test-sanitize leaves it out (several hundred runs of
# an ASan build would take most of CI's time); the normal ctest runs it.
find_program(NEUROHEX_PROBE_PYTHON python3)
if(NEUROHEX_PROBE_PYTHON)
  add_test(NAME bad_inputs.config_probe
    COMMAND ${NEUROHEX_PROBE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/config_probe.py
            --cli $<TARGET_FILE:neurohex> --jobs 2)
  set_tests_properties(bad_inputs.config_probe PROPERTIES TIMEOUT 600 LABELS probe
    ENVIRONMENT "TMPDIR=${NEUROHEX_TEST_TMPDIR}")
endif()
