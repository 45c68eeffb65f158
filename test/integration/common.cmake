add_executable(lcm_probe lcm_probe.cc)
target_include_directories(lcm_probe PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(lcm_probe PRIVATE marblebot_lcm_node)
set_target_properties(lcm_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
marblebot_warnings(lcm_probe)

# A real publisher and subscriber process pair over UDP multicast in a private namespace.
marblebot_integration_test(integration.lcm_pubsub TIMEOUT 30 COMMAND
  ${CMAKE_CURRENT_SOURCE_DIR}/lcm_pubsub.sh $<TARGET_FILE:lcm_probe>)

# Without a multicast route a node says what is wrong and how to fix it, and exits 1.
# Needs the private namespace (root) to remove the route; skipped (77) otherwise.
marblebot_integration_test(integration.lcm_missing_route TIMEOUT 20 COMMAND
  ${CMAKE_CURRENT_SOURCE_DIR}/lcm_missing_route.sh $<TARGET_FILE:lcm_probe>)
set_tests_properties(integration.lcm_missing_route PROPERTIES SKIP_RETURN_CODE 77)

# The kernel keeps fragmented messages (a CAMERA frame) out of a node that subscribes to no
# channel of large messages, and nothing else (common/lcm_datagram_filter.h).
add_executable(lcm_large_filter lcm_large_filter.cc)
target_include_directories(lcm_large_filter PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(lcm_large_filter PRIVATE marblebot_lcm_node)
set_target_properties(lcm_large_filter PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
marblebot_warnings(lcm_large_filter)
marblebot_integration_test(integration.lcm_large_filter TIMEOUT 30 COMMAND
  $<TARGET_FILE:lcm_large_filter>)
