# Unit tests of the simulator core (in-process, no LCM): physics, drive, marbles, config.
marblebot_test(sim_core_test
  SOURCES drive_test.cc drive_script_test.cc wall_boxes_test.cc grid_collider_test.cc
          marble_spawn_test.cc
          physics_test.cc config_test.cc simulator_sensing_test.cc odometry_test.cc
  DEPS marblebot_sim)

# The simulator's state as LCM messages (sim/messages.cc, compiled into the node).
if(TARGET marblebot_sim_sensors)
  marblebot_test(sim_messages_test
    SOURCES messages_test.cc ${CMAKE_SOURCE_DIR}/sim/messages.cc
    DEPS marblebot_sim marblebot::lcmtypes)
endif()

# The lockstep gate of marblebot-sim and the lockstep configuration check.
marblebot_test(sim_lockstep_gate_test SOURCES lockstep_gate_test.cc DEPS marblebot_sim)

# Bad input files: one line naming the file and field, exit code 2 (before any LCM).
if(TARGET marblebot-sim)
  set(sim_bad_config ${CMAKE_CURRENT_BINARY_DIR}/bad_sim_config.yaml)
  file(WRITE ${sim_bad_config} "drive:\n  max_linear: fast\n")
  add_test(NAME sim.bad_world_exits_2
           COMMAND bash -c "$<TARGET_FILE:marblebot-sim> --world /nonexistent/world.yaml 2> err.txt; s=$?; cat err.txt; [ $s -eq 2 ] && [ $(wc -l < err.txt) -eq 1 ] && grep -q world.yaml err.txt"
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_test(NAME sim.bad_config_exits_2
           COMMAND bash -c "$<TARGET_FILE:marblebot-sim> --world ${CMAKE_SOURCE_DIR}/test/integration/sim_worlds/corridor.yaml --config ${sim_bad_config} 2> err2.txt; s=$?; cat err2.txt; [ $s -eq 2 ] && [ $(wc -l < err2.txt) -eq 1 ] && grep -q drive.max_linear err2.txt"
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  # Lockstep with a lidar slower than the tick would wait out the timeout every other tick.
  # Bounded by `timeout`: a sim that accepted the configuration would wait for peers forever.
  set(sim_slow_lidar ${CMAKE_CURRENT_BINARY_DIR}/slow_lidar.yaml)
  file(WRITE ${sim_slow_lidar} "lidar:\n  rate_hz: 5\n")
  add_test(NAME sim.lockstep_slow_lidar_exits_2
           COMMAND bash -c "timeout 20 $<TARGET_FILE:marblebot-sim> --world ${CMAKE_SOURCE_DIR}/test/integration/sim_worlds/corridor.yaml --config ${sim_slow_lidar} --mode lockstep --lcm-url memq:// 2> err3.txt; s=$?; cat err3.txt; [ $s -eq 2 ] && [ $(wc -l < err3.txt) -eq 1 ] && grep -q 'slow_lidar.yaml: lidar.rate_hz' err3.txt"
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_test(NAME sim.smoke_drive_bad_script_exits_2
           COMMAND bash -c "$<TARGET_FILE:marblebot-smoke-drive> --script 'fly 2 s' --lcm-url memq://; [ $? -eq 2 ]")
endif()
