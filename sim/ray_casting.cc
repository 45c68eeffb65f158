#include "sim/ray_casting.h"

#include <cmath>
#include <limits>

namespace marblebot::sim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Per-axis stepping state of the traversal, in cell units along the ray.
struct AxisStep {
  int step;        // +1, −1 or 0 (ray parallel to the axis' grid lines)
  double t_next;   // ray distance to the next grid line on this axis
  double t_delta;  // ray distance between successive grid lines
};

AxisStep axisStep(double cell_coord, double dir, double resolution) {
  if (dir > 0.0) {
    const double to_line = std::floor(cell_coord) + 1.0 - cell_coord;
    return {1, to_line * resolution / dir, resolution / dir};
  }
  if (dir < 0.0) {
    const double to_line = cell_coord - std::floor(cell_coord);
    return {-1, to_line * resolution / -dir, resolution / -dir};
  }
  return {0, kInf, kInf};
}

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
  int col = static_cast<int>(std::floor(u));
  int j = static_cast<int>(std::floor(v));
  const Cell* cells = grid.cells().data();
  // Wall test on (col, j); the unsigned casts fold the four bounds checks into two.
  auto wall = [&](int c, int jj) {
    if (static_cast<unsigned>(c) >= static_cast<unsigned>(width) ||
        static_cast<unsigned>(jj) >= static_cast<unsigned>(height)) {
      return true;
    }
    return cells[static_cast<std::size_t>(height - 1 - jj) * width + c] == Cell::kOccupied;
  };
  if (wall(col, j)) return {0.0, WallFace::kInside};

  AxisStep ax = axisStep(u, direction.x(), res);
  AxisStep ay = axisStep(v, direction.y(), res);
  for (;;) {
    if (ax.t_next < ay.t_next) {
      if (ax.t_next > max_range) break;
      col += ax.step;
      if (wall(col, j)) return {ax.t_next, WallFace::kXFace};
      ax.t_next += ax.t_delta;
    } else {
      if (ay.t_next > max_range) break;
      j += ay.step;
      if (wall(col, j)) return {ay.t_next, WallFace::kYFace};
      ay.t_next += ay.t_delta;
    }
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
