add_library(neurohex_control
  foot_signal.cpp
  error_integrator.cpp
  reflexes.cpp
  backbone_gap.cpp
  backbone_climb.cpp
  climb_extension.cpp
  forward_model.cpp
  controller.cpp
  controller_checkpoint.cpp
  fault_monitor.cpp
  weights_file.cpp
  ablation.cpp
  novelty_gate.cpp
  gait_selector.cpp)
target_link_libraries(neurohex_control PUBLIC neurohex_core neurohex_cpg neurohex_reservoir)
target_link_libraries(neurohex_control PRIVATE nlohmann_json::nlohmann_json)
