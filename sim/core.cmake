# sim core: physics (ODE), drive, marbles, odometry and the simulator object as the plain
# C++ library marblebot_sim (no LCM); the LCM node marblebot-sim is a thin wrapper.
set(MARBLEBOT_SIM_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/config.cc
  ${CMAKE_CURRENT_LIST_DIR}/wall_boxes.cc
  ${CMAKE_CURRENT_LIST_DIR}/grid_collider.cc
  ${CMAKE_CURRENT_LIST_DIR}/marble_spawn.cc
  ${CMAKE_CURRENT_LIST_DIR}/drive.cc
  ${CMAKE_CURRENT_LIST_DIR}/drive_script.cc
  ${CMAKE_CURRENT_LIST_DIR}/odometry.cc
  ${CMAKE_CURRENT_LIST_DIR}/lockstep_gate.cc
  ${CMAKE_CURRENT_LIST_DIR}/physics.cc
  ${CMAKE_CURRENT_LIST_DIR}/simulator.cc)
set(MARBLEBOT_SIM_DEPS marblebot_common PkgConfig::ODE PkgConfig::YAMLCPP)

# The sensors (lidar, camera) come from sensors.cmake; without them the physics still
# builds and tests, but there is no node.
if(TARGET marblebot_sim_sensors)
  list(APPEND MARBLEBOT_SIM_SOURCES ${CMAKE_CURRENT_LIST_DIR}/sensing.cc)
  list(APPEND MARBLEBOT_SIM_DEPS marblebot_sim_sensors)
endif()
marblebot_library(marblebot_sim SOURCES ${MARBLEBOT_SIM_SOURCES} DEPS ${MARBLEBOT_SIM_DEPS})

if(TARGET marblebot_sim_sensors)
  marblebot_executable(marblebot-sim
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/sim_node.cc ${CMAKE_CURRENT_LIST_DIR}/messages.cc
    DEPS marblebot_sim marblebot_lcm_node nlohmann_json::nlohmann_json CLI11::CLI11)
  install(TARGETS marblebot-sim RUNTIME DESTINATION bin)
  install(FILES ${CMAKE_CURRENT_LIST_DIR}/sim.yaml DESTINATION share/marblebot/sim)
  # The default world of an installed marblebot-sim (common/data_path.h).
  install(DIRECTORY ${CMAKE_SOURCE_DIR}/worlds/ DESTINATION share/marblebot/worlds
          PATTERN src EXCLUDE)
endif()
