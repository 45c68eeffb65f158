# Issue 13: the whole stack under faults, realtime, across namespaces, nothing lost and
# whole-log determinism. The scenarios are scripts beside this file; log_check reads the
# lcm-logger files they leave.
if(TARGET marblebot-planner AND TARGET marblebot-sim AND TARGET marblebot-perception
   AND TARGET marblebot-control)
  add_executable(log_check log_check.cc)
  target_link_libraries(log_check PRIVATE marblebot::lcmtypes PkgConfig::LCM CLI11::CLI11
                                          nlohmann_json::nlohmann_json)
  target_include_directories(log_check PRIVATE ${CMAKE_SOURCE_DIR})
  set_target_properties(log_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  marblebot_warnings(log_check)
endif()

if(TARGET log_check)
  set(STACK_OUT ${CMAKE_BINARY_DIR}/test-output/stack)
  set(WORLDS ${CMAKE_SOURCE_DIR}/worlds)
  set(CHECK $<TARGET_FILE:log_check>)
  set(HERE ${CMAKE_CURRENT_SOURCE_DIR})
  # Realtime end to end: the sim paces at 4x the wall clock (MARBLEBOT_REALTIME_RTF: slower
  # in sanitizer trees), no lockstep to hide latency.
  set(RTF ${MARBLEBOT_REALTIME_RTF})
  marblebot_integration_test(integration.mission_realtime_smallworld TIMEOUT 120 COMMAND
    ${HERE}/mission_run.sh ${CMAKE_SOURCE_DIR} ${STACK_OUT}/realtime_smallworld
    ${WORLDS}/smallworld.yaml 1 --mode realtime --sim-args "--rtf ${RTF}" --max-sim-time 300
    --without logger)
  marblebot_integration_test(integration.mission_realtime_fiveroom TIMEOUT 240 COMMAND
    ${HERE}/mission_run.sh ${CMAKE_SOURCE_DIR} ${STACK_OUT}/realtime_fiveroom
    ${WORLDS}/fiveroom.yaml 1 --mode realtime --sim-args "--rtf ${RTF}" --max-sim-time 600
    --without logger)
  # Faults: a node killed mid-run (the robot stops, launch restarts it, the mission goes
  # on), the sim killed (every node notices and waits without a busy loop), the planner
  # restarted (it resumes), 5 % of received messages lost (no netem here: LcmNode's
  # MARBLEBOT_TEST_LOSS).
  marblebot_integration_test(integration.fault_kill_control TIMEOUT 150 COMMAND
    ${HERE}/fault_kill.sh ${CMAKE_SOURCE_DIR} ${CHECK} ${STACK_OUT}/kill_control
    ${WORLDS}/smallworld.yaml control 4 DRIVE 0.6)
  marblebot_integration_test(integration.fault_kill_perception TIMEOUT 150 COMMAND
    ${HERE}/fault_kill.sh ${CMAKE_SOURCE_DIR} ${CHECK} ${STACK_OUT}/kill_perception
    ${WORLDS}/smallworld.yaml perception 4 MARBLES 0.6)
  marblebot_integration_test(integration.fault_sim_lost TIMEOUT 150 COMMAND
    ${HERE}/sim_lost.sh ${CMAKE_SOURCE_DIR} ${CHECK} ${STACK_OUT}/sim_lost
    ${WORLDS}/smallworld.yaml)
  marblebot_integration_test(integration.fault_planner_resume TIMEOUT 300 COMMAND
    ${HERE}/planner_resume.sh ${CMAKE_SOURCE_DIR} ${CHECK} ${STACK_OUT}/planner_resume
    ${WORLDS}/fiveroom.yaml 50)
  marblebot_integration_test(integration.fault_loss_realtime TIMEOUT 150 COMMAND
    ${HERE}/mission_run.sh ${CMAKE_SOURCE_DIR} ${STACK_OUT}/loss
    ${WORLDS}/smallworld.yaml 1 --mode realtime --sim-args "--rtf ${RTF}" --max-sim-time 300
    --without logger)
  # Every MARBLE_EVENT lost, to every node (lockstep, so the same run each time): the
  # planner learns the collections from the simulator's count (SIM_STATUS) and ends done,
  # the learner leaves the run out of its store. The realtime 5 % loss above lost the last
  # event about once in twenty runs.
  marblebot_integration_test(integration.fault_marble_events_lost TIMEOUT 150 COMMAND
    ${HERE}/events_lost.sh ${CMAKE_SOURCE_DIR} ${STACK_OUT}/events_lost
    ${WORLDS}/smallworld.yaml)
  set_tests_properties(integration.fault_marble_events_lost PROPERTIES ENVIRONMENT
                       "BUILD_DIR=${CMAKE_BINARY_DIR};MARBLEBOT_TEST_LOSS=1:1:MARBLE_EVENT")
  # Nothing lost: what each node published against what lcm-logger recorded.
  marblebot_integration_test(integration.stack_nothing_lost TIMEOUT 150 COMMAND
    ${HERE}/nothing_lost.sh ${CMAKE_SOURCE_DIR} ${CHECK} ${STACK_OUT}/nothing_lost
    ${WORLDS}/fiveroom.yaml)
  # Across machines: the sim in its own network namespace, over a veth pair, ttl=1.
  marblebot_integration_test(integration.stack_netns_split TIMEOUT 150 COMMAND
    ${HERE}/netns_split.sh ${CMAKE_SOURCE_DIR} ${WORLDS}/smallworld.yaml ${STACK_OUT}/netns_split)
  set_tests_properties(integration.stack_netns_split PROPERTIES SKIP_RETURN_CODE 77)
  # Realtime runs pace against the wall clock: run alone, so that a parallel test's CPU
  # does not make the nodes miss their ticks (fault_loss_realtime failed once under -j2).
  set_tests_properties(integration.mission_realtime_smallworld integration.fault_kill_control
                       integration.fault_kill_perception integration.fault_sim_lost
                       integration.fault_planner_resume integration.fault_loss_realtime
                       integration.stack_netns_split PROPERTIES RUN_SERIAL TRUE)
  # mission_realtime_fiveroom was labelled flaky until 2026-12-18 (a 60-90 s stall at room
  # 5); 15 of 15 runs then passed without it, 2 of 2 under ASan (docs/testing.md).
  set_tests_properties(integration.mission_realtime_fiveroom PROPERTIES RUN_SERIAL TRUE)
  foreach(t mission_realtime_smallworld mission_realtime_fiveroom fault_kill_control
          fault_kill_perception fault_sim_lost fault_planner_resume stack_nothing_lost
          stack_netns_split)
    set_tests_properties(integration.${t} PROPERTIES ENVIRONMENT
                         "BUILD_DIR=${CMAKE_BINARY_DIR};MARBLEBOT_TEST_RTF=${RTF}")
  endforeach()
  set_tests_properties(integration.fault_loss_realtime PROPERTIES ENVIRONMENT
                       "BUILD_DIR=${CMAKE_BINARY_DIR};MARBLEBOT_TEST_LOSS=0.05:13;MARBLEBOT_TEST_RTF=${RTF}")
endif()

# Replaying a log into perception twice gives the same output, message for message.
if(TARGET log_check)
  add_executable(perception_lockstep_replay perception_lockstep_replay.cc)
  target_include_directories(perception_lockstep_replay PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(perception_lockstep_replay PRIVATE marblebot_lcm_node CLI11::CLI11)
  set_target_properties(perception_lockstep_replay PROPERTIES
                        RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  marblebot_warnings(perception_lockstep_replay)
  marblebot_integration_test(integration.perception_replay_twice_identical TIMEOUT 150 COMMAND
    ${CMAKE_CURRENT_SOURCE_DIR}/perception_replay_twice.sh ${CMAKE_SOURCE_DIR}
    $<TARGET_FILE:perception_lockstep_replay> ${STACK_OUT}/replay_twice ${WORLDS}/smallworld.yaml)
  set_tests_properties(integration.perception_replay_twice_identical PROPERTIES
                       ENVIRONMENT BUILD_DIR=${CMAKE_BINARY_DIR})
endif()
