# planning: pure planning libraries (no LCM) -> marblebot_planning.
# Planners: brushfire map, A* and skeleton roadmap, smoothing, path following, tangent bug,
# and the evaluation oracle (shortest any-angle path lengths, Held–Karp tours).
marblebot_library(marblebot_planning
  SOURCES brushfire.cc astar.cc roadmap.cc smoothing.cc path_planner.cc path_follower.cc
          oracle.cc held_karp.cc tangent_bug.cc
  DEPS marblebot_common PkgConfig::OPENCV)
