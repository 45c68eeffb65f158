// A* on the 8-connected grid of a brushfire map, with a cost that grows as a cell nears a
// wall: cells with less clearance than the robot radius are forbidden, and a step through
// a cell with clearance c below `comfort` costs (1 + weight·(comfort − c)/comfort) times
// its length. The planner then prefers the middle of doorways and corridors without
// leaving the straight line in open rooms. The heuristic (octile distance) stays
// admissible because every factor is ≥ 1.
#pragma once

#include <vector>

#include "planning/brushfire.h"

namespace marblebot::planning {

struct GridCostConfig {
  double robot_radius = 0.35;  // m
  double comfort = 1.0;        // m
  double weight = 2.0;
};

// Cell path from start to goal inclusive; empty when the goal cannot be reached (both
// cells must already be allowed: clearance ≥ robot_radius).
std::vector<Pixel> gridAStar(const Brushfire& brushfire, Pixel start, Pixel goal,
                             const GridCostConfig& config);

}  // namespace marblebot::planning
