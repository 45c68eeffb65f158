marblebot_test(perception_unit_tests
  SOURCES scan_points_test.cc line_fit_test.cc lines_test.cc lidar_marbles_test.cc
          camera_marbles_test.cc camera_cone_test.cc fusion_test.cc occupancy_map_test.cc occupancy_map_properties_test.cc pipeline_test.cc
          sensor_pairing_test.cc circle_fit_test.cc corner_fit_test.cc corner_context_test.cc building_axes_test.cc chord_screen_test.cc
          floor_sphere_test.cc
  DEPS marblebot_perception PkgConfig::YAMLCPP)
marblebot_test_paths(perception_unit_tests)  # rendered frames in test/perception/data

# The evaluation's scoring rules and ground truth, the σ estimate and the shipped config.
marblebot_test(perception_eval_tests
  SOURCES perception_scoring_test.cc perception_truth_test.cc scan_noise_test.cc free_space_test.cc
          wall_truth_test.cc
  DEPS marblebot_perception_scoring PkgConfig::YAMLCPP)

# The node's message conversions (perception/frame_message).
marblebot_test(perception_messages_test SOURCES frame_message_test.cc DEPS marblebot_perception_messages)
