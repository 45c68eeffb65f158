# The viewer on a recorded smallworld run (summary PNG and MP4 checked against the log)
# and tools/replay --rerun (no difference on a lockstep log, one after a parameter change).
if(TARGET marblebot-viewer AND TARGET marblebot-sim AND TARGET marblebot-planner)
  marblebot_integration_test(integration.viewer_replay TIMEOUT 180 COMMAND
    ${CMAKE_CURRENT_SOURCE_DIR}/viewer_replay.sh ${CMAKE_SOURCE_DIR} $<TARGET_FILE:viewer_check>
    ${CMAKE_BINARY_DIR}/test-output/viewer_replay)
endif()

# Bad input on the bus (issue 13 point 4): marblebot-bus-fuzz sends garbage on every
# channel at 1 kHz for 3 s while the whole stack runs bigworld in lockstep; every node
# counts each message sent on its channels, none exits abnormally, every marble is
# collected. Bigworld, not fiveroom: fiveroom's mission (about 190 s simulated) ended inside
# the 3 s once the stack ran at 28x real time, and bigworld's (about 700 s) outlasts the
# fuzzing at any speed the stack can reach. The full 10 s at 1 kHz is a documented command
# (docs/benchmarks.md, "Bad input on the bus").
if(TARGET marblebot-bus-fuzz AND TARGET marblebot-planner AND TARGET marblebot-learner)
  marblebot_integration_test(integration.bus_fuzz_stack_survives TIMEOUT 300 COMMAND
    ${CMAKE_CURRENT_SOURCE_DIR}/bus_fuzz.sh ${CMAKE_SOURCE_DIR} $<TARGET_FILE:marblebot-bus-fuzz>
    ${CMAKE_BINARY_DIR}/test-output/bus_fuzz ${CMAKE_SOURCE_DIR}/worlds/${MARBLEBOT_BUS_FUZZ_WORLD}.yaml 1 3 1000
    --max-sim-time 1500)
  set_tests_properties(integration.bus_fuzz_stack_survives PROPERTIES
                       ENVIRONMENT BUILD_DIR=${CMAKE_BINARY_DIR})
endif()
