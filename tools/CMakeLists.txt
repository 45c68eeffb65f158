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

# control: the controller-step benchmark and the membership-function / surface plotter.
marblebot_executable(marblebot-bench-control
  SOURCES bench_control.cc
  DEPS marblebot_control benchmark::benchmark)
marblebot_executable(marblebot-fuzzy-plot
  SOURCES fuzzy_plot.cc
  DEPS marblebot_control PkgConfig::FUZZYLITE CLI11::CLI11)
# The in-process evaluation needs the simulator library (marblebot_sim with its sensors).
if(TARGET marblebot_sim AND TARGET marblebot_sim_sensors)
  marblebot_executable(marblebot-control-eval
    SOURCES control_eval.cc
    DEPS marblebot_control marblebot_sim PkgConfig::OPENCV nlohmann_json::nlohmann_json CLI11::CLI11)
endif()

# A fixed waypoint tour on GOAL: the planner's stand-in for the demo.
marblebot_executable(marblebot-goal-tour
  SOURCES goal_tour.cc
  DEPS marblebot_lcm_node CLI11::CLI11)

# A picture of a recorded run: path and collected marbles over the world.
marblebot_executable(marblebot-run-picture
  SOURCES run_picture.cc
  DEPS marblebot_common marblebot::lcmtypes PkgConfig::OPENCV CLI11::CLI11)

# In-process experiments (tools/experiments/).
add_subdirectory(experiments)

# perception: the evaluation against ground truth and the benchmark (they need the simulator).
include(${CMAKE_CURRENT_SOURCE_DIR}/eval/perception_targets.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/bench/perception_targets.cmake)
