# control: the fuzzy controller (FuzzyLite engines from .fll files) -> marblebot-control.
# The library is plain C++ (no LCM) on marblebot_core alone: no simulator, no OpenCV (its
# evaluation lives in tools/eval). The node is a thin LCM wrapper around it.
marblebot_library(marblebot_control
  SOURCES fuzzy_engine.cc scan_features.cc goal_features.cc controller.cc control_loop.cc
          control_config.cc
  DEPS marblebot_core PkgConfig::FUZZYLITE PkgConfig::YAMLCPP)

marblebot_executable(marblebot-control
  SOURCES control_node.cc
  DEPS marblebot_control marblebot_lcm_node CLI11::CLI11)

# An installed tree finds its engine at <prefix>/share/marblebot/control (common/data_path.h).
install(TARGETS marblebot-control RUNTIME DESTINATION bin)
install(FILES obstacle_goal.fll control.yaml DESTINATION share/marblebot/control)
