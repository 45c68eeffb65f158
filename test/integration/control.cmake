# marblebot-control with the real marblebot-sim in lockstep, over UDP multicast, each
# scenario in a private namespace (test/control/control_scenario.sh, control_judge).
if(TARGET marblebot-sim AND TARGET marblebot-control AND TARGET control_judge)
  set(CONTROL_SCENARIO ${CMAKE_SOURCE_DIR}/test/control/control_scenario.sh
      ${CMAKE_BINARY_DIR}/bin $<TARGET_FILE:control_judge>)
  set(SMALLWORLD ${CMAKE_SOURCE_DIR}/worlds/smallworld.yaml)

  # Across a room: smallworld's west room, from the start (-4, 1.5) heading east to its
  # far south-east corner, 6.5 m away.
  marblebot_integration_test(integration.control_goal_across_room TIMEOUT 90 COMMAND
    ${CONTROL_SCENARIO} ${SMALLWORLD} -- --goal -1.0,-4.0 --timeout 40)
  # Through smallworld's doorway, from 2 m before it to 2 m past it.
  marblebot_integration_test(integration.control_doorway TIMEOUT 90 COMMAND
    ${CONTROL_SCENARIO} ${SMALLWORLD} --start doorway:0 -- --scenario doorway:0 --timeout 30)
  # The one marble the simulator spawns, given as a KIND_MARBLE goal: driven into, collected.
  marblebot_integration_test(integration.control_collects_marble TIMEOUT 90 COMMAND
    ${CONTROL_SCENARIO} ${SMALLWORLD} --marbles 1 --seed 3 -- --marble --timeout 60)
  # Deadman: GOAL stops after 3 s; from 1 s later every DRIVE is a stop and the robot halts.
  # Also garbage on SCAN, GOAL and POSE_TRUTH: counted by marblebot-control, which carries on.
  marblebot_integration_test(integration.control_deadman_and_garbage TIMEOUT 90 COMMAND
    ${CONTROL_SCENARIO} ${SMALLWORLD} -- --goal -1.5,3.5 --stop-goal-after 3 --garble 5 --timeout 20)
  # Ten seeded random goals in free line of sight, one after another, without a collision.
  marblebot_integration_test(integration.control_random_goals TIMEOUT 150 COMMAND
    ${CONTROL_SCENARIO} ${SMALLWORLD} --seed 11 -- --random 10 --timeout 120)
endif()

# Issue 12, realtime: a node stopped during a burst answers the newest SCAN and counts every
# other one as skipped.
if(TARGET marblebot-control)
  add_executable(chain_probe chain_probe.cc)
  target_include_directories(chain_probe PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(chain_probe PRIVATE marblebot_lcm_node)
  set_target_properties(chain_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  marblebot_warnings(chain_probe)
  marblebot_integration_test(integration.chain_realtime_burst_counts_skips TIMEOUT 60 COMMAND
    ${CMAKE_CURRENT_SOURCE_DIR}/chain_realtime_burst.sh $<TARGET_FILE:marblebot-control>
    $<TARGET_FILE:chain_probe> ${CMAKE_SOURCE_DIR})
endif()
