# perception: lidar lines and marbles, camera marbles, fusion and the occupancy map
# (plain C++ in marblebot_perception), the node marblebot-perception, its evaluation and
# benchmarks.
marblebot_library(marblebot_perception
  SOURCES scan_points.cc line_fit.cc line_extraction.cc incremental_lines.cc
          split_and_merge.cc circle_fit.cc lidar_marbles.cc camera_marbles.cc
          marble_fusion.cc occupancy_map.cc pipeline.cc sensor_pairing.cc
  DEPS marblebot_common PkgConfig::EIGEN3 PkgConfig::OPENCV PkgConfig::YAMLCPP)

marblebot_executable(marblebot-perception
  SOURCES perception_main.cc
  DEPS marblebot_perception marblebot_lcm_node CLI11::CLI11)

# The evaluation renders its sensor data with the simulator's own sensor code.
marblebot_library(marblebot_perception_eval SOURCES eval_truth.cc DEPS marblebot_perception)
marblebot_executable(marblebot-perception-eval
  SOURCES perception_eval.cc
  DEPS marblebot_perception_eval marblebot_sim_sensors marblebot_sim CLI11::CLI11 nlohmann_json::nlohmann_json)

# Google Benchmark of each algorithm on simulator-rendered data (run from the source root).
marblebot_executable(marblebot-bench-perception
  SOURCES perception_bench.cc
  DEPS marblebot_perception marblebot_sim_sensors benchmark::benchmark)
target_compile_definitions(marblebot-bench-perception PRIVATE
  MARBLEBOT_WORLD="${CMAKE_SOURCE_DIR}/worlds/bigworld.yaml")
