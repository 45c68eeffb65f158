# tools: command-line tools around the stack (scripts live beside this file).
marblebot_executable(marblebot-world
  SOURCES world_tool.cc
  DEPS marblebot_common nlohmann_json::nlohmann_json)

marblebot_executable(marblebot-draw-world
  SOURCES draw_world.cc
  DEPS marblebot_common PkgConfig::YAMLCPP PkgConfig::OPENCV)
