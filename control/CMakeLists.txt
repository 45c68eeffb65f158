# control: the fuzzy controller (FuzzyLite engines from .fll files) -> marblebot-control.
# The library is plain C++ (no LCM); the node is a thin LCM wrapper around it.
marblebot_library(marblebot_control
  SOURCES fuzzy_engine.cc scan_features.cc goal_features.cc controller.cc control_loop.cc
          control_config.cc eval_scenarios.cc
  DEPS marblebot_common PkgConfig::FUZZYLITE PkgConfig::YAMLCPP PkgConfig::OPENCV)
target_compile_definitions(marblebot_control PRIVATE
  MARBLEBOT_CONTROL_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

marblebot_executable(marblebot-control
  SOURCES control_node.cc
  DEPS marblebot_control marblebot_lcm_node CLI11::CLI11)
