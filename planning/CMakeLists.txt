# planning: see ../DESIGN notes in docs/architecture.md; built by its issue.

# The mission (coverage, viewpoints, the state machine) on the room graph and the path
# planner, and the marblebot-planner node that runs it.
if(TARGET marblebot_planning)
  marblebot_library(marblebot_mission
    SOURCES coverage.cc viewpoints.cc mission.cc
    DEPS marblebot_planning marblebot_common PkgConfig::OPENCV)
  marblebot_executable(marblebot-planner
    SOURCES planner_main.cc
    DEPS marblebot_mission marblebot_lcm_node nlohmann_json::nlohmann_json CLI11::CLI11)
endif()
