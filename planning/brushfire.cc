#include "planning/brushfire.h"

#include <algorithm>
#include <cmath>

#include "common/clearance.h"

namespace marblebot::planning {

Brushfire::Brushfire(const GridMap& map) : map_(map), clearance_(clearanceMetres(map)) {}

double Brushfire::segmentClearance(const Vec2& a, const Vec2& b, double stop_below) const {
  const double step = map_.resolution() / 4.0;
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
  double lowest = at(a);
  for (int i = 1; i <= n && lowest >= stop_below; ++i) {
    lowest = std::min(lowest, at(Vec2(a + (b - a) * (static_cast<double>(i) / n))));
  }
  return lowest;
}

double Brushfire::pathClearance(const std::vector<Vec2>& path) const {
  if (path.empty()) return 0.0;
  double lowest = at(path.front());
  for (std::size_t i = 1; i < path.size(); ++i) {
    lowest = std::min(lowest, segmentClearance(path[i - 1], path[i]));
  }
  return lowest;
}

}  // namespace marblebot::planning
