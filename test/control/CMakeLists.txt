marblebot_test(control_test
  SOURCES controller_test.cc scan_features_test.cc control_loop_test.cc bad_engine_test.cc
          control_config_test.cc eval_scenarios_test.cc
  DEPS marblebot_control)
