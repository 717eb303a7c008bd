add_library(neurohex_cpg
  so2_oscillator.cpp
  pcpg.cpp
  psn.cpp
  vrn.cpp
  premotor.cpp
  leg_coordination.cpp
  joint_mapping.cpp
  heading_keeper.cpp
  gait.cpp
  cpg.cpp
  gait_analysis.cpp)
target_link_libraries(neurohex_cpg PUBLIC neurohex_core)
