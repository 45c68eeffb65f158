# Unit tests of the planning library, one binary per area; append yours.
marblebot_test(planning_rooms_test
  SOURCES room_graph_test.cc room_paths_test.cc room_export_test.cc segmentation_test.cc floor_mask_test.cc
          segmentation_properties_test.cc room_doorways_properties_test.cc rooms_tool_test.cc
  DEPS marblebot_planning)
add_dependencies(planning_rooms_test marblebot-rooms)

# The mission: coverage, viewpoints and the state machine on the real room graph and planner.
if(TARGET marblebot_mission)
  marblebot_test(mission_test
    SOURCES mission_test.cc mission_coverage_test.cc
    DEPS marblebot_mission)
  marblebot_test(mission_messages_test SOURCES mission_messages_test.cc DEPS marblebot_mission_messages)
endif()

# Unit tests of the planners (pure, in-process): model-based planners against the oracle,
# the oracle against an analytic case, Held–Karp against brute force, tangent bug on
# scans ray-cast by the simulator's ray casting.
if(TARGET marblebot_planning AND TARGET marblebot_sim_sensors)
  marblebot_test(planning_planners_test
    SOURCES path_planner_test.cc path_follower_properties_test.cc astar_properties_test.cc oracle_test.cc oracle_properties_test.cc tangent_bug_test.cc
    DEPS marblebot_planning marblebot_sim_sensors)
endif()
