add_library(neurohex_sweep spec.cpp spec_conflicts.cpp spec_paths.cpp folder.cpp runner.cpp results.cpp points.cpp)
target_link_libraries(neurohex_sweep PUBLIC neurohex_core PRIVATE nlohmann_json::nlohmann_json)
