# The whole stack (sim, perception, control, planner, lcm-logger) in lockstep over UDP
# multicast through tools/launch, each scenario in a private namespace (netns-run).
if(TARGET marblebot-planner AND TARGET marblebot-sim AND TARGET marblebot-perception
   AND TARGET marblebot-control)
  add_executable(mission_digest mission_digest.cc)
  target_link_libraries(mission_digest PRIVATE marblebot::lcmtypes PkgConfig::LCM)
  set_target_properties(mission_digest PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  marblebot_warnings(mission_digest)

  set(MISSION_OUT ${CMAKE_BINARY_DIR}/test-output/mission)
  set(WORLDS ${CMAKE_SOURCE_DIR}/worlds)
  # The mission collects every marble: smallworld (2 marbles) and fiveroom (5).
  marblebot_integration_test(integration.mission_smallworld TIMEOUT 240 COMMAND
    ${CMAKE_CURRENT_SOURCE_DIR}/mission_run.sh ${CMAKE_SOURCE_DIR} ${MISSION_OUT}/smallworld
    ${WORLDS}/smallworld.yaml 1 --max-sim-time 600)
  marblebot_integration_test(integration.mission_fiveroom TIMEOUT 400 COMMAND
    ${CMAKE_CURRENT_SOURCE_DIR}/mission_run.sh ${CMAKE_SOURCE_DIR} ${MISSION_OUT}/fiveroom
    ${WORLDS}/fiveroom.yaml 1 --max-sim-time 900)
  # Whole-chain determinism: two runs, identical logs (every channel, message for message,
  # but the wall-clock HEARTBEAT and SIM_STATUS), MARBLE_EVENTs and final POSE_TRUTH.
  marblebot_integration_test(integration.mission_chain_determinism TIMEOUT 400 COMMAND
    ${CMAKE_CURRENT_SOURCE_DIR}/mission_determinism.sh ${CMAKE_SOURCE_DIR}
    $<TARGET_FILE:mission_digest> ${MISSION_OUT}/determinism ${WORLDS}/fiveroom.yaml 1
    $<TARGET_FILE:log_check>)
  # Ctrl-C: tools/launch stops every process it started.
  marblebot_integration_test(integration.launch_sigint_leaves_no_process TIMEOUT 120 COMMAND
    ${CMAKE_CURRENT_SOURCE_DIR}/launch_sigint.sh ${CMAKE_SOURCE_DIR} ${MISSION_OUT}/sigint
    ${WORLDS}/fiveroom.yaml)
endif()
foreach(t mission_smallworld mission_fiveroom mission_chain_determinism launch_sigint_leaves_no_process)
  if(TEST integration.${t})
    set_tests_properties(integration.${t} PROPERTIES ENVIRONMENT BUILD_DIR=${CMAKE_BINARY_DIR})
  endif()
endforeach()

# Issue 12, nothing skipped silently: in lockstep every node answers every tick (0 skipped,
# 0 late, from each node's exit summary).
if(TEST integration.mission_smallworld)
  marblebot_integration_test(integration.chain_lockstep_nothing_skipped TIMEOUT 240 COMMAND
    ${CMAKE_CURRENT_SOURCE_DIR}/chain_lockstep_counts.sh ${CMAKE_SOURCE_DIR}
    ${MISSION_OUT}/chain_counts ${WORLDS}/smallworld.yaml)
  set_tests_properties(integration.chain_lockstep_nothing_skipped PROPERTIES
                       ENVIRONMENT BUILD_DIR=${CMAKE_BINARY_DIR})
endif()
