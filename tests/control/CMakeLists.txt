neurohex_add_test(control_tests
  SOURCES test_foot_signal.cpp test_error_integrator.cpp test_backbone.cpp test_controller.cpp test_weights_file.cpp
  LIBS neurohex_control)
