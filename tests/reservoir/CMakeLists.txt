neurohex_add_test(reservoir_tests
  SOURCES test_params.cpp test_spectral.cpp test_reservoir.cpp test_intrinsic_plasticity.cpp
          test_rls_readout.cpp test_esn.cpp test_model_file.cpp test_real_data.cpp test_checkpoint.cpp
  LIBS neurohex_reservoir)
# Separate executable: it replaces the global operator new to count allocations.
neurohex_add_test(reservoir_alloc_tests SOURCES test_no_allocation.cpp LIBS neurohex_reservoir)
neurohex_add_test(reservoir_cli_tests SOURCES test_cli_fm.cpp LIBS neurohex_reservoir)
add_dependencies(reservoir_cli_tests neurohex)
