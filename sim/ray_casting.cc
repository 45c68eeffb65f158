#include "sim/ray_casting.h"

#include <cmath>
#include <limits>

#include "common/grid_traversal.h"

namespace marblebot::sim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

WallHit castGridRay(const GridMap& grid, const Vec2& origin, const Vec2& direction,
                    double max_range) {
  const double res = grid.resolution();
  // Continuous cell coordinates with j counting rows upwards from the south edge, so both
  // axes grow with the world axes; image row = height − 1 − j.
  const double u = (origin.x() - grid.origin().x()) / res;
  const double v = (origin.y() - grid.origin().y()) / res;
  const int width = grid.width();
  const int height = grid.height();
  const Cell* cells = grid.cells().data();
  // Wall test on (col, j); the unsigned casts fold the four bounds checks into two.
  auto wall = [&](int c, int jj) {
    if (static_cast<unsigned>(c) >= static_cast<unsigned>(width) ||
        static_cast<unsigned>(jj) >= static_cast<unsigned>(height)) {
      return true;
    }
    return cells[static_cast<std::size_t>(height - 1 - jj) * width + c] == Cell::kOccupied;
  };
  GridRay ray(Vec2(u, v), direction, res);
  if (wall(ray.col(), ray.row())) return {0.0, WallFace::kInside};
  while (ray.nextDistance() <= max_range) {
    const double t = ray.step();
    if (wall(ray.col(), ray.row()))
      return {t, ray.crossedX() ? WallFace::kXFace : WallFace::kYFace};
  }
  return {kInf, WallFace::kNone};
}

double rayCircleDistance(const Vec2& origin, const Vec2& direction, const Vec2& centre,
                         double radius) {
  const Vec2 oc = centre - origin;
  const double c = oc.squaredNorm() - radius * radius;
  if (c <= 0.0) return 0.0;
  const double b = oc.dot(direction);  // distance to the closest approach
  if (b <= 0.0) return kInf;           // outside and moving away
  const double disc = b * b - c;
  if (disc < 0.0) return kInf;
  // b − sqrt(disc) = c / (b + sqrt(disc)): the second form keeps precision at grazing.
  return c / (b + std::sqrt(disc));
}

double sphereSectionRadius(double radius, double height) {
  const double dz = height - radius;
  const double r2 = radius * radius - dz * dz;
  return r2 > 0.0 ? std::sqrt(r2) : 0.0;
}

}  // namespace marblebot::sim
