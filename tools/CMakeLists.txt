# tools: command-line tools around the stack (scripts live beside this file).
# --info uses the simulator's box merge and the planner's segmentation.
marblebot_executable(marblebot-world
  SOURCES world_tool.cc
  DEPS marblebot_common marblebot_sim marblebot_planning nlohmann_json::nlohmann_json)

marblebot_executable(marblebot-draw-world
  SOURCES draw_world.cc
  DEPS marblebot_common PkgConfig::YAMLCPP PkgConfig::OPENCV)

# Generated test worlds: the cluttered office floor and the tiny arena (issue 10).
marblebot_executable(marblebot-make-cluttered-world
  SOURCES make_cluttered_world.cc
  DEPS marblebot_common PkgConfig::OPENCV CLI11::CLI11)

# Drives the simulator from a script (a lockstep peer for tests and smoke runs).
if(TARGET marblebot_sim)
  marblebot_executable(marblebot-smoke-drive
    SOURCES smoke_drive.cc
    DEPS marblebot_sim marblebot_lcm_node PkgConfig::YAMLCPP CLI11::CLI11)
endif()

# control: the membership-function / surface plotter.
marblebot_executable(marblebot-fuzzy-plot
  SOURCES fuzzy_plot.cc
  DEPS marblebot_control PkgConfig::FUZZYLITE CLI11::CLI11)

# A fixed waypoint tour on GOAL: the planner's stand-in for the demo.
marblebot_executable(marblebot-goal-tour
  SOURCES goal_tour.cc
  DEPS marblebot_lcm_node CLI11::CLI11)

# A picture of a recorded run: path and collected marbles over the world.
marblebot_executable(marblebot-run-picture
  SOURCES run_picture.cc
  DEPS marblebot_common marblebot::lcmtypes PkgConfig::OPENCV CLI11::CLI11)

# Two LCM logs compared channel by channel (tools/replay --rerun).
marblebot_executable(marblebot-log-diff
  SOURCES log_diff.cc
  DEPS marblebot_core marblebot::lcmtypes CLI11::CLI11)

# The viewer: live LCM or a log, window, PNG snapshots, MP4, summary (tools/viewer/).
add_subdirectory(viewer)

# In-process experiments (tools/experiments/).
add_subdirectory(experiments)

# Evaluations (tools/eval/) and benchmarks (tools/bench/): code that scores or times the
# parts, kept out of their libraries so that a library never links what only its
# evaluation needs (the simulator, OpenCV). One <part>.cmake per part, file names
# prefixed by the part (sim_*, control_*, perception_*), so each part adds its own.
# MARBLEBOT_BENCHMARKS=OFF leaves the benchmarks out (the sanitizer trees of tools/sanitize:
# no test runs them).
option(MARBLEBOT_BENCHMARKS "build the benchmarks of tools/bench" ON)
file(GLOB marblebot_tool_parts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/eval/*.cmake)
if(MARBLEBOT_BENCHMARKS)
  file(GLOB marblebot_bench_parts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cmake)
  list(APPEND marblebot_tool_parts ${marblebot_bench_parts})
endif()
list(SORT marblebot_tool_parts)
foreach(part ${marblebot_tool_parts})
  include(${part})
endforeach()

# common/progress.h for the shell experiments and benchmarks (one call per trial).
marblebot_executable(marblebot-progress
  SOURCES progress.cc
  DEPS marblebot_core CLI11::CLI11)

# Bad input on every channel while the stack runs (issue 13, docs/testing.md): the garbage
# is a plain library (unit tested: none of it decodes), the tool a thin node around it.
marblebot_library(marblebot_bus_fuzz
  SOURCES bus_fuzz/garbage.cc
  DEPS marblebot_lcm_node)
marblebot_executable(marblebot-bus-fuzz
  SOURCES bus_fuzz/main.cc
  DEPS marblebot_bus_fuzz CLI11::CLI11 nlohmann_json::nlohmann_json)
