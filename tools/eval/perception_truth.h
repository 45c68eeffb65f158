// Ground truth for the perception evaluation, from the world grid the simulator's sensors
// use: the wall line each noise-free lidar hit lies on (the straight pieces of the map's
// free-space boundary, tools/eval/wall_truth.h, so diagonal and ragged walls are scored
// too), the marble each hit lies on, and the wall corners (grid vertices where the walls
// turn), where a marble detection is the seed's known failure. Pure functions of the grid
// and the hit points: no rendering here.
#pragma once

#include <map>
#include <optional>
#include <vector>

#include "common/grid_map.h"
#include "perception/line_fit.h"
#include "tools/eval/wall_truth.h"

namespace marblebot::perception::eval {

// True when a line matches a wall line within the tolerances (both in one frame; a line
// through the frame origin may carry either normal, so the flipped form matches too).
bool matchesWall(const Line& line, const Line& wall, double max_dr, double max_dalpha);

// Grid vertices where walls turn: of the four cells around the vertex, one or three are
// occupied, or two diagonal ones (every convex and concave wall corner).
std::vector<Vec2> wallCorners(const GridMap& grid);

// A marble as the truth knows it: id, centre (world) and the radius of its circle in the
// scan plane.
struct TruthMarble {
  int id = 0;
  Vec2 centre = Vec2::Zero();
  double section_radius = 0.49;
};

// What the noise-free hits of one sweep saw: hits per wall (index into WallTruth::walls),
// beams per marble.
struct HitTruth {
  std::map<int, std::vector<Vec2>> wall_hits;
  std::map<int, int> marble_beams;  // marble id → beams whose hit lies on it
};

// Sorts noise-free world-frame hit points: a hit within `marble_tolerance` of a marble's
// section circle is on that marble, else on the wall of its cell face (if any).
HitTruth classifyHits(const WallTruth& walls, const std::vector<Vec2>& hits,
                      const std::vector<TruthMarble>& marbles, double marble_tolerance = 0.01);

}  // namespace marblebot::perception::eval
