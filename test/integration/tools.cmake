# The viewer on a recorded smallworld run (summary PNG and MP4 checked against the log)
# and tools/replay --rerun (no difference on a lockstep log, one after a parameter change).
if(TARGET marblebot-viewer AND TARGET marblebot-sim AND TARGET marblebot-planner)
  marblebot_integration_test(integration.viewer_replay TIMEOUT 180 COMMAND
    ${CMAKE_CURRENT_SOURCE_DIR}/viewer_replay.sh ${CMAKE_SOURCE_DIR} $<TARGET_FILE:viewer_check>
    ${CMAKE_BINARY_DIR}/test-output/viewer_replay)
endif()
