marblebot_test(common_test
  SOURCES geometry_test.cc grid_map_test.cc world_test.cc world_bad_input_test.cc
          world_layout_test.cc project_worlds_test.cc yaml_fields_test.cc cli_test.cc
          world_picture_test.cc marble_capacity_test.cc marble_capacity_properties_test.cc
          cluttered_map_test.cc
  DEPS marblebot_common)
add_dependencies(common_test marblebot-world marblebot-draw-world)

marblebot_test(lcm_node_test SOURCES lcm_node_test.cc lcm_log_feed_test.cc tick_ledger_test.cc pose_message_test.cc
               sim_status_message_test.cc DEPS marblebot_lcm_node)

# The shared helpers: random draws, the log limit, data-file lookup, grid traversal, wall
# distances, the config-file reader.
marblebot_test(common_helpers_test
  SOURCES rng_test.cc log_limit_test.cc data_path_test.cc grid_traversal_test.cc
          wall_distance_test.cc config_file_test.cc log_test.cc progress_test.cc plot_test.cc
  DEPS marblebot_common)
