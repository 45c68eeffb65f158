// What the robot's sensors have seen of the floor, measured by ray casting on the map:
// the lidar (a sector of 260° about the heading) and the camera (60°), each out to the
// range at which perception still finds a marble. A floor cell counts as seen when a ray
// enters it before any wall or unknown cell: a marble standing there would have been in
// view. Pure C++ on a GridMap; the mission keeps one SeenGrid for the whole run.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "common/geometry.h"
#include "common/grid_map.h"

namespace marblebot::planning {

struct SensorFootprint {
  // The lidar reaches 10 m; perception needs 4 beams on a marble (DESIGN: 200 beams over
  // 260°), which a 1 m marble gives out to about 14 m, so the range that counts is the
  // lidar's. A margin keeps the far fringe, where a marble is one noisy arc, out.
  double lidar_range = 8.0;    // m
  double lidar_fov = 4.5379;   // rad (260°), centred on the heading
  double camera_range = 8.0;   // m
  double camera_fov = 1.0472;  // rad (60°)
  double ray_step = 0.01;      // rad between cast rays (at 8 m: 8 cm, under a cell)
};

// Calls mark(index) for every cell (row-major index into grid.cells()) a ray from `from`
// enters within `range` (sampled every half cell), over `fov` radians about `heading` (≥ 2π: all
// round). The ray stops at the first cell that is not free; the start cell counts.
template <class Mark>
void castVisible(const GridMap& grid, const Vec2& from, double heading, double fov, double range,
                 double ray_step, Mark&& mark);

class SeenGrid {
 public:
  SeenGrid() = default;
  explicit SeenGrid(const GridMap& grid);

  // Marks what the lidar and the camera see from `pose`.
  void look(const Pose2D& pose, const SensorFootprint& sensors);
  // The cells `look(pose, sensors)` would mark that are not seen yet, without marking
  // them (markAll does): the cast can run ahead, while nothing changes what is seen.
  std::vector<int> unseenInView(const Pose2D& pose, const SensorFootprint& sensors) const;
  void markAll(const std::vector<int>& cells);
  // Marks what a full turn at `position` would see out to `range`.
  void lookAround(const Vec2& position, double range, double ray_step);

  bool seen(int index) const { return seen_[static_cast<std::size_t>(index)] != 0; }
  void markSeen(int index) { seen_[static_cast<std::size_t>(index)] = 1; }
  // Fraction of `cells` (indices) seen; 1 for an empty list.
  double coverage(const std::vector<int>& cells) const;
  std::size_t countSeen() const;
  const GridMap& grid() const { return *grid_; }

 private:
  const GridMap* grid_ = nullptr;
  std::vector<std::uint8_t> seen_;
};

// ---- template definition ----

template <class Mark>
void castVisible(const GridMap& grid, const Vec2& from, double heading, double fov, double range,
                 double ray_step, Mark&& mark) {
  const Pixel origin = grid.worldToPixel(from);
  if (!grid.contains(origin) || grid.at(origin) != Cell::kFree) return;
  const double s = grid.resolution();
  const double step = 0.5 * s;  // half a cell: no cell on the ray is skipped over
  const bool all_round = fov >= 2.0 * M_PI;
  const double span = all_round ? 2.0 * M_PI : fov;
  const int rays = std::max(1, static_cast<int>(std::ceil(span / ray_step)));
  const double first = all_round ? 0.0 : heading - 0.5 * fov;
  mark(origin.row * grid.width() + origin.col);
  // The planner does this every tick (some 90,000 samples on bigworld), so the sample's
  // pixel is worked out here rather than through GridMap::worldToPixel, with the same
  // arithmetic (so the same cells): inside the image exactly when 0 <= u < width and
  // 0 <= v < height, and there floor is the integer part.
  const double ox = grid.origin().x(), oy = grid.origin().y();
  const int width = grid.width(), height = grid.height();
  const Cell* cells = grid.cells().data();
  for (int i = 0; i < rays; ++i) {
    const double a = first + (all_round ? i * span / rays : i * span / std::max(1, rays - 1));
    const double dx = std::cos(a), dy = std::sin(a);
    for (double d = step; d <= range; d += step) {
      const double u = (from.x() + d * dx - ox) / s;
      const double v = (from.y() + d * dy - oy) / s;
      if (!(u >= 0.0 && u < width && v >= 0.0 && v < height)) break;
      const int index = (height - 1 - static_cast<int>(v)) * width + static_cast<int>(u);
      if (cells[index] != Cell::kFree) break;
      mark(index);
    }
  }
}

}  // namespace marblebot::planning
