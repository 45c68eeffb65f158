# marblebot-viewer: the scene (messages folded into plain values) and its drawing are a
# library, so tests draw without LCM; the executable is the thin LCM part.
marblebot_library(marblebot_viewer
  SOURCES scene.cc draw.cc video.cc
  DEPS marblebot_common marblebot::lcmtypes PkgConfig::OPENCV)

marblebot_executable(marblebot-viewer
  SOURCES viewer_main.cc
  DEPS marblebot_viewer marblebot_lcm_node CLI11::CLI11)
