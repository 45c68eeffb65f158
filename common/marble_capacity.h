// How many marbles fit in a world's free space, and where: from the distance transform
// (issue 10). The places a marble centre may take are the free points whose exact distance
// to every non-free cell is above the radius (+ a margin) and that keep clear of the robot
// start; marbles are packed greedily over those cells, in image order, each at least a
// diameter (+ margin) from the ones before. The count is a lower bound of the true maximum
// that is always achievable (the packing is a placement), so a world that asks for at most
// that many can always be populated. (The check it replaces tried only lattice points
// aligned with the map origin and refused a 4 x 3 m arena with room for several.)
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/geometry.h"
#include "common/grid_map.h"

namespace marblebot {

struct MarbleFit {
  double radius = 0.5;         // m
  Vec2 start = Vec2::Zero();   // the robot start
  double start_keepout = 0.6;  // m between the start and a marble's surface
  double margin = 1e-3;        // m of air between a marble and a wall or another marble
};

// The greedy packing: marble centres, in image order; stops after `limit` marbles.
std::vector<Vec2> packMarbles(const GridMap& grid, const MarbleFit& fit,
                              std::size_t limit = SIZE_MAX);

// packMarbles(...).size(): how many fit (at most `limit`: the loader asks only whether
// the world's count fits, and counts them all when it does not).
int marbleCapacity(const GridMap& grid, const MarbleFit& fit, std::size_t limit = SIZE_MAX);

}  // namespace marblebot
