# planning: rooms (room graph, segmentation, export), planners and the mission, as one pure
# library. A plain list of sources: append yours.
# Planners: brushfire map, A* and skeleton roadmap, smoothing, path following, tangent bug,
# and the evaluation oracle (shortest any-angle path lengths, Held–Karp tours).
marblebot_library(marblebot_planning
  SOURCES
    segmentation.cc
    segmentation_score.cc
    room_paths.cc
    room_doorways.cc
    room_graph.cc
    room_export.cc
    room_picture.cc
    brushfire.cc astar.cc roadmap.cc smoothing.cc path_planner.cc path_follower.cc
    oracle.cc held_karp.cc tangent_bug.cc
  DEPS marblebot_common PkgConfig::OPENCV nlohmann_json::nlohmann_json)

# marblebot-rooms: a world's room graph, segmentation score, CSV/JSON export, picture.
marblebot_executable(marblebot-rooms
  SOURCES rooms_tool.cc
  DEPS marblebot_planning CLI11::CLI11)

# The mission (coverage, viewpoints, the state machine) on the room graph and the path
# planner, and the marblebot-planner node that runs it.
if(TARGET marblebot_planning)
  marblebot_library(marblebot_mission
    SOURCES coverage.cc viewpoints.cc mission.cc
    DEPS marblebot_planning marblebot_common PkgConfig::OPENCV)
  # The node's message conversions, shared with its fuzz target (test/fuzz).
  marblebot_library(marblebot_mission_messages
    SOURCES mission_messages.cc
    DEPS marblebot_mission marblebot_lcm_node)
  marblebot_executable(marblebot-planner
    SOURCES planner_main.cc
    DEPS marblebot_mission_messages nlohmann_json::nlohmann_json CLI11::CLI11)
endif()
