add_library(neurohex_experiment
  cpg_agent.cpp
  weights_sensor_check.cpp
  run_config.cpp
  contact_agreement.cpp
  metrics.cpp
  series_log.cpp
  progress.cpp
  runner.cpp
  recorder.cpp
  adaptive_agent.cpp
  training.cpp
  limits.cpp
  parallel.cpp
  weight_log.cpp)
target_link_libraries(neurohex_experiment
  PUBLIC neurohex_core neurohex_sim neurohex_cpg neurohex_control neurohex_render
         nlohmann_json::nlohmann_json)
