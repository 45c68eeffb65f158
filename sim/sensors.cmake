# The simulated sensors: pure C++ (no ODE, no LCM), reused by perception's evaluation.
marblebot_library(marblebot_sim_sensors
  SOURCES ray_casting.cc lidar.cc camera.cc
  DEPS marblebot_common)
