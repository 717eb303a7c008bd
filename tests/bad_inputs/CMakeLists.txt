# Runs every bad input of cases.yaml through the built neurohex (exit code, message, empty
# stdout, no crash) and checks that docs/bad-inputs.md names every case.
neurohex_add_test(test_bad_inputs
  SOURCES test_bad_inputs.cpp
  LIBS neurohex_core yaml-cpp nlohmann_json::nlohmann_json)
add_dependencies(test_bad_inputs neurohex)
