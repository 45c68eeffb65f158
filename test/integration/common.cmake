add_executable(lcm_probe lcm_probe.cc)
target_include_directories(lcm_probe PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(lcm_probe PRIVATE marblebot_lcm_node)
set_target_properties(lcm_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
marblebot_warnings(lcm_probe)

# A real publisher and subscriber process pair over UDP multicast in a private namespace.
marblebot_integration_test(integration.lcm_pubsub TIMEOUT 30 COMMAND
  bash -c "'$<TARGET_FILE:lcm_probe>' subscribe --count 20 & sub=$!; '$<TARGET_FILE:lcm_probe>' publish; pub=$?; wait $sub && exit $pub")
