# Unit tests of the simulator core (in-process, no LCM): physics, drive, marbles, config.
marblebot_test(sim_core_test
  SOURCES drive_test.cc wall_boxes_test.cc marble_spawn_test.cc physics_test.cc config_test.cc
  DEPS marblebot_sim)
