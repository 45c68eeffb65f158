# The control evaluation's scenario generator (tools/eval/control_eval_scenarios.*).
marblebot_test(control_eval_scenarios_test
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/control_eval_scenarios_test.cc
  DEPS marblebot_control_eval)
# How the evaluation judges a run (tools/eval/control_eval_judging.h, header-only).
marblebot_test(control_eval_judging_test
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/control_eval_judging_test.cc
  DEPS marblebot_common)
