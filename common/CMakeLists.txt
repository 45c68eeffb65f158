# common: what several parts need. The plain library has no LCM inside; the node helper
# is a separate library that every process links.
marblebot_library(marblebot_common
  SOURCES geometry.cc grid_map.cc yaml_fields.cc world.cc clearance.cc world_picture.cc world_layout.cc log.cc
          cli.cc
  DEPS PkgConfig::EIGEN3 PkgConfig::OPENCV PkgConfig::YAMLCPP CLI11::CLI11)

marblebot_library(marblebot_lcm_node
  SOURCES lcm_node.cc scan_message.cc
  DEPS marblebot_common marblebot::lcmtypes)
