# perception: lidar lines and marbles, camera marbles, fusion and the occupancy map
# (plain C++ in marblebot_perception) and the node marblebot-perception. The evaluation and
# the benchmark, which render sensor data with the simulator, are in tools/eval and tools/bench.
marblebot_library(marblebot_perception
  SOURCES scan_points.cc line_fit.cc line_extraction.cc incremental_lines.cc
          split_and_merge.cc circle_fit.cc corner_fit.cc corner_context.cc building_axes.cc lidar_marble_config.cc chord_screen.cc lidar_marbles.cc
          floor_sphere.cc camera_cone.cc camera_marbles.cc
          marble_fusion.cc occupancy_map.cc scan_noise.cc pipeline.cc sensor_pairing.cc
  DEPS marblebot_common PkgConfig::EIGEN3 PkgConfig::OPENCV PkgConfig::YAMLCPP)

# The node's message conversions, shared with its fuzz target (test/fuzz).
marblebot_library(marblebot_perception_messages
  SOURCES frame_message.cc
  DEPS marblebot_perception marblebot_lcm_node)

marblebot_executable(marblebot-perception
  SOURCES perception_main.cc
  DEPS marblebot_perception_messages CLI11::CLI11)
