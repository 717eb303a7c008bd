add_library(neurohex_sweep spec.cpp runner.cpp results.cpp points.cpp)
target_include_directories(neurohex_sweep PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(neurohex_sweep PUBLIC neurohex_core PRIVATE nlohmann_json::nlohmann_json)
