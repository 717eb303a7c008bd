add_library(neurohex_control
  foot_signal.cpp
  error_integrator.cpp
  reflexes.cpp
  backbone_gap.cpp
  backbone_climb.cpp)
target_include_directories(neurohex_control PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(neurohex_control PUBLIC neurohex_core)
