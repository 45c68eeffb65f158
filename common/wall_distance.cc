#include "common/wall_distance.h"

#include <algorithm>
#include <cmath>

#include "common/clearance.h"

namespace marblebot {

double distanceToObstacle(const GridMap& grid, const Vec2& p, double max_distance) {
  const double half = 0.5 * grid.resolution();
  const Pixel lo = grid.worldToPixel(p + Vec2{-max_distance, max_distance});
  const Pixel hi = grid.worldToPixel(p + Vec2{max_distance, -max_distance});
  double best = max_distance;
  for (int row = lo.row; row <= hi.row; ++row) {
    for (int col = lo.col; col <= hi.col; ++col) {
      const Pixel cell{col, row};
      if (grid.at(cell) == Cell::kFree) continue;
      const Vec2 c = grid.pixelCentre(cell);
      const double dx = std::max(0.0, std::fabs(p.x() - c.x()) - half);
      const double dy = std::max(0.0, std::fabs(p.y() - c.y()) - half);
      best = std::min(best, std::hypot(dx, dy));
    }
  }
  return best;
}

WallDistance::WallDistance(const GridMap& grid) : grid_(grid), clearance_(clearanceMetres(grid)) {}

double WallDistance::coarse(const Vec2& p) const { return clearanceAt(clearance_, grid_, p); }

double WallDistance::at(const Vec2& p) const {
  if (!grid_.isFree(p)) return 0.0;
  // The transform is measured from the cell centre: p is at most half a diagonal away
  // from it, so the exact answer lies within this bound.
  return distanceToObstacle(grid_, p, coarse(p) + 1.5 * grid_.resolution());
}

bool WallDistance::lineClear(const Vec2& a, const Vec2& b, double clearance) const {
  const double length = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(length / 0.05)));
  for (int i = 0; i <= n; ++i) {
    if (coarse(a + (b - a) * (static_cast<double>(i) / n)) < clearance) return false;
  }
  return true;
}

}  // namespace marblebot
