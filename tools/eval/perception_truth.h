// Ground truth for the perception evaluation, from the world grid the simulator's sensors
// use: the wall line each noise-free lidar hit lies on (walls are cell faces, so every
// wall line is x = const or y = const), the marble each hit lies on, and the wall corners
// (grid vertices where the walls turn), where a marble detection is the seed's known
// failure. Pure functions of the grid and the hit points: no rendering here.
#pragma once

#include <map>
#include <optional>
#include <vector>

#include "common/grid_map.h"
#include "perception/line_fit.h"

namespace marblebot::perception::eval {

// A wall line of the grid: x = value (vertical) or y = value (horizontal), world frame.
struct WallLine {
  bool vertical = true;
  long index = 0;  // grid line number from the origin
  auto operator<=>(const WallLine&) const = default;
};

// The world-frame normal form of a wall line (r ≥ 0).
Line wallLineNormalForm(const GridMap& grid, const WallLine& wall);

// The wall line a hit point lies on, when it lies on a cell face (within `tolerance`) and
// not on a vertex (where two faces meet and the face is ambiguous).
std::optional<WallLine> wallLineOfHit(const GridMap& grid, const Vec2& hit,
                                      double tolerance = 1e-4);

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

// What the noise-free hits of one sweep saw: hits per wall line, beams per marble.
struct HitTruth {
  std::map<WallLine, std::vector<Vec2>> wall_hits;
  std::map<int, int> marble_beams;  // marble id → beams whose hit lies on it
};

// Sorts noise-free world-frame hit points: a hit within `marble_tolerance` of a marble's
// section circle is on that marble, else on the wall line of its cell face (if any).
HitTruth classifyHits(const GridMap& grid, const std::vector<Vec2>& hits,
                      const std::vector<TruthMarble>& marbles, double marble_tolerance = 0.01);

}  // namespace marblebot::perception::eval
