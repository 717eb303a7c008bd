# End-to-end tests driven by shell scripts (exit 77 = skipped).
add_test(NAME integration.slurm_sweep
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep.sh $<TARGET_FILE:neurohex> ${CMAKE_SOURCE_DIR})
set_tests_properties(integration.slurm_sweep PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
  RUN_SERIAL TRUE)
