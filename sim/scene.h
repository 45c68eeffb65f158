// What the simulated sensors see: the static walls (the world's occupancy grid, extruded
// to wall_height) and the marbles still in play. Physics owns the truth; it hands the
// sensors a Scene each time they fire, so lidar and camera code stays pure and can be
// reused by perception's evaluation to render the same sensors without ODE.
#pragma once

#include <vector>

#include "common/geometry.h"
#include "common/grid_map.h"

namespace marblebot::sim {

struct SceneMarble {
  int id = 0;
  Vec2 position;        // centre in the world plane; the sphere rests on the floor (z = radius)
  double radius = 0.5;  // m
};

struct Scene {
  const GridMap* walls = nullptr;    // occupied cells are walls from the floor to wall_height
  double wall_height = 2.0;          // m
  std::vector<SceneMarble> marbles;  // only marbles not yet collected
};

}  // namespace marblebot::sim
