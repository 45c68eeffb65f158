marblebot_test(control_test
  SOURCES controller_test.cc scan_features_test.cc control_loop_test.cc bad_engine_test.cc
          control_config_test.cc
  DEPS marblebot_control)

# The control integration tests' goal publisher and referee (test/integration/control.cmake).
if(TARGET marblebot_sim AND TARGET marblebot_sim_sensors)
  add_executable(control_judge control_judge.cc)
  target_include_directories(control_judge PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(control_judge PRIVATE marblebot_control marblebot_control_eval marblebot_sim marblebot_lcm_node
                                              PkgConfig::YAMLCPP nlohmann_json::nlohmann_json CLI11::CLI11)
  set_target_properties(control_judge PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  marblebot_warnings(control_judge)
endif()
