# tools: command-line tools around the stack (scripts live beside this file).
marblebot_executable(marblebot-world
  SOURCES world_tool.cc
  DEPS marblebot_common nlohmann_json::nlohmann_json)

marblebot_executable(marblebot-draw-world
  SOURCES draw_world.cc
  DEPS marblebot_common PkgConfig::YAMLCPP PkgConfig::OPENCV)

# Drives the simulator from a script (a lockstep peer for tests and smoke runs).
if(TARGET marblebot_sim)
  marblebot_executable(marblebot-smoke-drive
    SOURCES smoke_drive.cc
    DEPS marblebot_sim marblebot_lcm_node PkgConfig::YAMLCPP CLI11::CLI11)
endif()
