# Lidar and camera: exact ranges and projections checked against analytic geometry.
marblebot_test(sim_sensors_test
  SOURCES lidar_test.cc camera_test.cc
  DEPS marblebot_sim_sensors)

# The lidar's noise pinned to the project's own normal draw (common/rng.h).
marblebot_test(sim_lidar_noise_test SOURCES lidar_noise_test.cc DEPS marblebot_sim_sensors)
