#include "common/grid_map.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marblebot {

GridMap::GridMap(int width, int height, double resolution, Vec2 origin, std::vector<Cell> cells)
    : width_(width),
      height_(height),
      resolution_(resolution),
      origin_(std::move(origin)),
      cells_(std::move(cells)) {
  if (width <= 0 || height <= 0 || !(resolution > 0.0) ||
      cells_.size() != static_cast<std::size_t>(width) * height) {
    throw std::invalid_argument("GridMap: inconsistent size, resolution or cell count");
  }
}

Pixel GridMap::worldToPixel(const Vec2& world) const {
  const double u = (world.x() - origin_.x()) / resolution_;
  const double v = (world.y() - origin_.y()) / resolution_;
  // A point far outside (a garbage position from a message: -6e263 m, found by
  // fuzz_learner_messages) or not finite maps to a pixel far outside, never through an
  // int conversion that overflows (undefined). 2^30 px is beyond any map.
  constexpr double kFar = 1 << 30;
  const auto index = [&](double t) {
    return static_cast<int>(std::isnan(t) ? -kFar : std::clamp(std::floor(t), -kFar, kFar));
  };
  return {index(u), height_ - 1 - index(v)};
}

Vec2 GridMap::pixelCentre(Pixel p) const {
  return {origin_.x() + (p.col + 0.5) * resolution_,
          origin_.y() + (height_ - p.row - 0.5) * resolution_};
}

std::size_t GridMap::countCells(Cell state) const {
  return static_cast<std::size_t>(std::count(cells_.begin(), cells_.end(), state));
}

}  // namespace marblebot
