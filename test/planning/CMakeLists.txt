# Unit tests of the planners (pure, in-process): model-based planners against the oracle,
# the oracle against an analytic case, Held–Karp against brute force, tangent bug on
# scans ray-cast by the simulator's ray casting.
if(TARGET marblebot_planning AND TARGET marblebot_sim_sensors)
  marblebot_test(planning_planners_test
    SOURCES path_planner_test.cc oracle_test.cc tangent_bug_test.cc
    DEPS marblebot_planning marblebot_sim_sensors)
endif()
