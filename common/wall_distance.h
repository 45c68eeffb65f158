// Distance from a point to the nearest wall: exact, to the nearest non-free cell's square
// (walls, unknown cells, everything outside the map). The one query behind marble
// spawning (sim), the evaluation scenarios' clearances and the closest approach the
// control evaluation and its integration judge report.
#pragma once

#include <opencv2/core.hpp>

#include "common/grid_map.h"

namespace marblebot {

// Exact distance from `p` to the nearest non-free cell square, searching the cells within
// `max_distance` (returns max_distance when none is nearer); 0 inside a non-free cell.
double distanceToObstacle(const GridMap& grid, const Vec2& p, double max_distance);

// The same query for many points of one grid: the distance transform (common/clearance.h)
// bounds each answer, so a query reads only the few cells within that bound.
class WallDistance {
 public:
  explicit WallDistance(const GridMap& grid);
  // Exact distance (m) from `p` to the nearest non-free cell's square.
  double at(const Vec2& p) const;
  // The distance transform's value at p's cell (coarse: from the cell centre).
  double coarse(const Vec2& p) const;
  // Whether every point of the segment a–b (sampled every 5 cm) has coarse() ≥ clearance.
  bool lineClear(const Vec2& a, const Vec2& b, double clearance) const;

 private:
  const GridMap& grid_;
  cv::Mat clearance_;
};

}  // namespace marblebot
