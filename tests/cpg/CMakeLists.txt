neurohex_add_test(cpg_tests
  SOURCES
    test_oscillator.cpp
    test_pcpg.cpp
    test_leg_coordination.cpp
    test_joint_mapping.cpp
    test_heading_keeper.cpp
    test_gaits.cpp
    test_limits.cpp
    test_determinism.cpp
    test_gait_change.cpp
    test_params.cpp
  LIBS neurohex_cpg)
neurohex_add_test(cpg_cli_tests SOURCES test_cli_gait.cpp LIBS neurohex_core nlohmann_json::nlohmann_json)
add_dependencies(cpg_cli_tests neurohex)
# Own executable: it replaces the global operator new to count allocations.
neurohex_add_test(cpg_alloc_tests SOURCES test_no_alloc.cpp LIBS neurohex_cpg)
