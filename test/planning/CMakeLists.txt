# The mission: coverage, viewpoints and the state machine on the real room graph and planner.
if(TARGET marblebot_mission)
  marblebot_test(mission_test
    SOURCES mission_test.cc mission_coverage_test.cc
    DEPS marblebot_mission)
endif()
