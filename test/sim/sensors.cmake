# Lidar and camera: exact ranges and projections checked against analytic geometry.
marblebot_test(sim_sensors_test
  SOURCES lidar_test.cc camera_test.cc
  DEPS marblebot_sim_sensors)
