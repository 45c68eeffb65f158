# marblebot-sim as real processes over UDP multicast, each scenario in a private namespace.
if(TARGET marblebot-sim AND TARGET marblebot-smoke-drive)
  foreach(tool sim_recorder lcm_garbage sim_control_probe)
    add_executable(${tool} ${tool}.cc)
    target_include_directories(${tool} PRIVATE ${CMAKE_SOURCE_DIR})
    target_link_libraries(${tool} PRIVATE marblebot_lcm_node CLI11::CLI11)
    if(tool STREQUAL "sim_recorder")
      target_link_libraries(${tool} PRIVATE marblebot_sim)  # the drive script
    endif()
    set_target_properties(${tool} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
    marblebot_warnings(${tool})
    add_dependencies(${tool} marblebot-sim marblebot-smoke-drive)
  endforeach()
  set(SIM_TEST_WORLD ${CMAKE_CURRENT_SOURCE_DIR}/sim_worlds/corridor.yaml)

  # Same world, seed and stack twice in lockstep => identical runs, message for message.
  marblebot_integration_test(integration.sim_lockstep_determinism TIMEOUT 120 COMMAND
    ${CMAKE_CURRENT_SOURCE_DIR}/sim_lockstep_determinism.sh ${CMAKE_BINARY_DIR}/bin
    $<TARGET_FILE:sim_recorder> ${SIM_TEST_WORLD} ${CMAKE_BINARY_DIR}/tests/sim_lockstep)

  # Garbled, wrong-type and absurd DRIVE / SIM_CONTROL: counted, dropped, still running.
  marblebot_integration_test(integration.sim_garbage TIMEOUT 60 COMMAND
    ${CMAKE_CURRENT_SOURCE_DIR}/sim_garbage.sh ${CMAKE_BINARY_DIR}/bin
    $<TARGET_FILE:lcm_garbage> ${SIM_TEST_WORLD})

  # SIM_CONTROL: pause holds simulation time, resume moves it, reset takes a new seed, quit.
  marblebot_integration_test(integration.sim_control TIMEOUT 60 COMMAND
    ${CMAKE_CURRENT_SOURCE_DIR}/sim_control.sh ${CMAKE_BINARY_DIR}/bin
    $<TARGET_FILE:sim_control_probe> ${SIM_TEST_WORLD})

  # --expect a node that never comes: after timing.expect_timeout, one line naming it, exit 1.
  marblebot_integration_test(integration.sim_expect_timeout TIMEOUT 30 COMMAND
    ${CMAKE_CURRENT_SOURCE_DIR}/sim_expect_timeout.sh ${CMAKE_BINARY_DIR}/bin ${SIM_TEST_WORLD})
endif()
