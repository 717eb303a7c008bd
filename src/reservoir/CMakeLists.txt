add_library(neurohex_reservoir
  params.cpp
  spectral.cpp
  reservoir.cpp
  intrinsic_plasticity.cpp
  rls_readout.cpp
  esn.cpp
  evaluate.cpp
  model_file.cpp
  checkpoint.cpp)
target_link_libraries(neurohex_reservoir
  PUBLIC neurohex_core Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json)
