# perception: a real marblebot-perception process answering a real test publisher.
add_executable(perception_probe perception_probe.cc)
target_include_directories(perception_probe PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(perception_probe PRIVATE marblebot_perception marblebot_lcm_node)
set_target_properties(perception_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
marblebot_warnings(perception_probe)

# The node answers every good tick, drops bad SCAN/CAMERA messages with a count, keeps
# running, and writes its map on SIGTERM.
marblebot_integration_test(integration.perception_node TIMEOUT 60 COMMAND
  ${CMAKE_CURRENT_SOURCE_DIR}/perception_node.sh $<TARGET_FILE:marblebot-perception>
  $<TARGET_FILE:perception_probe> ${CMAKE_SOURCE_DIR}/worlds/smallworld.yaml)

# Record a live session with lcm-logger, replay it with lcm-logplayer: same detections.
marblebot_integration_test(integration.perception_replay TIMEOUT 90 COMMAND
  ${CMAKE_CURRENT_SOURCE_DIR}/perception_replay.sh $<TARGET_FILE:marblebot-perception>
  $<TARGET_FILE:perception_probe>)
