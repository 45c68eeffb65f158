# common: what several parts need. None of it has LCM inside except the node helper, a
# separate library that every process links.
# marblebot_core: geometry, grids, config files, logging, command lines, random numbers and
# data-file lookup, without OpenCV (marblebot_control builds on it alone).
marblebot_library(marblebot_core
  SOURCES geometry.cc grid_map.cc yaml_fields.cc config_file.cc log.cc cli.cc data_path.cc
          progress.cc plot.cc
  DEPS PkgConfig::EIGEN3 PkgConfig::YAMLCPP CLI11::CLI11)

# marblebot_common: worlds (images through OpenCV), clearance and wall distances, pictures.
marblebot_library(marblebot_common
  SOURCES world.cc clearance.cc wall_distance.cc world_picture.cc world_layout.cc
          cluttered_map.cc marble_capacity.cc
  DEPS marblebot_core PkgConfig::OPENCV)

marblebot_library(marblebot_lcm_node
  SOURCES lcm_node.cc lcm_datagram_filter.cc lcm_log_feed.cc scan_message.cc pose_message.cc
          sim_status_message.cc
          tick_ledger.cc tick_timing.cc
  DEPS marblebot_core marblebot::lcmtypes nlohmann_json::nlohmann_json)

# The build tree looks like an install tree to common/data_path.h: build/share/marblebot/
# links to the source folders that hold data (and to ../shared), so build/bin and
# build/tests find them wherever the build folder is (BUILD_DIR of tools/build).
set(marblebot_build_share ${CMAKE_BINARY_DIR}/share/marblebot)
file(MAKE_DIRECTORY ${marblebot_build_share})
foreach(folder worlds control sim)
  file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${folder} ${marblebot_build_share}/${folder} SYMBOLIC)
endforeach()
file(CREATE_LINK ${MARBLEBOT_SHARED_DIR} ${marblebot_build_share}/shared SYMBOLIC)
