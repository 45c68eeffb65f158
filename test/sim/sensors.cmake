# Lidar and camera: exact ranges and projections checked against analytic geometry.
marblebot_test(sim_sensors_test
  SOURCES lidar_test.cc camera_test.cc
  DEPS marblebot_sim_sensors)

# Time per scan and per frame (Google Benchmark; a separate command, not a ctest test).
marblebot_executable(marblebot-bench-sim-sensors
  SOURCES sensors_bench.cc
  DEPS marblebot_sim_sensors benchmark::benchmark)
target_compile_definitions(marblebot-bench-sim-sensors PRIVATE
  MARBLEBOT_SOURCE_DIR="${CMAKE_SOURCE_DIR}" MARBLEBOT_SHARED_DIR="${MARBLEBOT_SHARED_DIR}")

# The pictures in docs/sim-sensors.md (offline, OpenCV).
marblebot_executable(marblebot-sim-sensors-pictures
  SOURCES sensors_pictures.cc
  DEPS marblebot_sim_sensors PkgConfig::OPENCV CLI11::CLI11)
