add_library(neurohex_experiment
  cpg_agent.cpp
  weights_sensor_check.cpp
  run_config.cpp
  contact_agreement.cpp
  metrics.cpp
  series_log.cpp
  progress.cpp
  runner.cpp
  signals.cpp
  episode.cpp
  recorder.cpp
  adaptive_agent.cpp
  training.cpp
  limits.cpp
  reproduce.cpp
  reproduce_fig3.cpp
  reproduce_runs.cpp
  reproduce_util.cpp)
target_include_directories(neurohex_experiment PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(neurohex_experiment
  PUBLIC neurohex_core neurohex_sim neurohex_cpg neurohex_control neurohex_render
         nlohmann_json::nlohmann_json)
set_source_files_properties(reproduce.cpp PROPERTIES COMPILE_DEFINITIONS
  "NEUROHEX_REPRO_PLOTS_DIR=\"${CMAKE_SOURCE_DIR}/scripts/plots\";NEUROHEX_REPRO_DATA_DIR=\"${CMAKE_SOURCE_DIR}/../shared/data\"")
