neurohex_add_test(test_cli_vocab
  SOURCES test_cli_vocab.cpp
  LIBS neurohex_experiment neurohex_sweep nlohmann_json::nlohmann_json yaml-cpp)
add_dependencies(test_cli_vocab neurohex)
