neurohex_add_test(control_tests
  SOURCES test_foot_signal.cpp test_error_integrator.cpp test_backbone.cpp test_climb_extension.cpp test_controller.cpp test_weights_file.cpp test_fault_monitor.cpp
          test_controller_reset.cpp test_controller_checkpoint.cpp
  LIBS neurohex_control)

# The 10⁶-step soak runs alone so that it does not serialise the fast tests. Label soak: the
# sanitizer run leaves it out (111 s there, 8–13 s in the Release build; the control tests
# cover the same code under ASan + UBSan).
neurohex_add_test(control_soak_tests
  SOURCES test_soak.cpp
  LIBS neurohex_control
  LABELS soak)

neurohex_add_test(novelty_gate_tests
  SOURCES test_novelty_gate.cpp
  LIBS neurohex_control)
neurohex_add_test(control_gait_selector_tests
  SOURCES test_gait_selector.cpp
  LIBS neurohex_control)
target_compile_definitions(control_gait_selector_tests PRIVATE
  NEUROHEX_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
