// Ground truth for the perception evaluation, from the world grid the simulator's sensors
// use: the wall line each noise-free lidar hit lies on (walls are cell faces, so every
// wall line is x = const or y = const), and the wall corners (grid vertices where the
// walls turn), where a marble detection is the seed's known failure.
#pragma once

#include <map>
#include <optional>
#include <vector>

#include "common/grid_map.h"
#include "perception/line_fit.h"

namespace marblebot::perception {

// A wall line of the grid: x = value (vertical) or y = value (horizontal), world frame.
struct WallLine {
  bool vertical = true;
  long index = 0;  // grid line number from the origin
  auto operator<=>(const WallLine&) const = default;
};

// The world-frame normal form of a wall line (r ≥ 0).
Line wallLineNormalForm(const GridMap& grid, const WallLine& wall);

// The wall line a hit point lies on, when it lies on a cell face (within `tolerance`).
std::optional<WallLine> wallLineOfHit(const GridMap& grid, const Vec2& hit,
                                      double tolerance = 1e-4);

// True when a world-frame line matches a wall line within the evaluation tolerances.
bool matchesWall(const Line& world_line, const Line& wall, double max_dr, double max_dalpha);

// Grid vertices where walls turn: of the four cells around the vertex, one or three are
// occupied, or two diagonal ones (every convex and concave wall corner).
std::vector<Vec2> wallCorners(const GridMap& grid);

}  // namespace marblebot::perception
