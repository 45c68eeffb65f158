// The cells a ray crosses in a uniform grid, in order (Amanatides & Woo, "A fast voxel
// traversal algorithm", 1987): the one traversal behind the simulated lidar's wall hits
// (sim/ray_casting.cc) and the occupancy map's free-space beams (perception). Header-only:
// it is the inner loop of every scan.
#pragma once

#include <cmath>
#include <limits>

#include "common/geometry.h"

namespace marblebot {

class GridRay {
 public:
  // `start` in continuous cell coordinates (cell (c, r) covers [c, c+1) × [r, r+1)), both
  // axes growing with the world's; `direction` in the caller's units, of any length;
  // `cell_size` is one cell in those units. Distances are along `direction` in the same
  // units divided by its length, i.e. metres for a unit direction and metres per cell, or
  // the fraction of the segment for direction = end − start and cell_size = 1.
  GridRay(const Vec2& start, const Vec2& direction, double cell_size)
      : col_(static_cast<int>(std::floor(start.x()))),
        row_(static_cast<int>(std::floor(start.y()))),
        x_(axis(start.x(), direction.x(), cell_size)),
        y_(axis(start.y(), direction.y(), cell_size)) {}

  int col() const { return col_; }
  int row() const { return row_; }
  // The distance at which the next cell is entered (+infinity for a zero direction).
  double nextDistance() const { return std::min(x_.next, y_.next); }
  // Moves into the next cell and returns the distance at which it was entered. On a tie
  // (a ray through a grid corner) the row step comes first.
  double step() {
    crossed_x_ = x_.next < y_.next;
    Axis& a = crossed_x_ ? x_ : y_;
    (crossed_x_ ? col_ : row_) += a.step;
    const double entered = a.next;
    a.next += a.delta;
    return entered;
  }
  // Whether the last step crossed a grid line of constant x (a face normal to x).
  bool crossedX() const { return crossed_x_; }

 private:
  struct Axis {
    int step;      // +1, −1 or 0 (ray parallel to this axis' grid lines)
    double next;   // distance to the next grid line on this axis
    double delta;  // distance between successive grid lines
  };

  static Axis axis(double coord, double dir, double cell_size) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    if (dir > 0.0) return {1, (std::floor(coord) + 1.0 - coord) * cell_size / dir, cell_size / dir};
    if (dir < 0.0) return {-1, (coord - std::floor(coord)) * cell_size / -dir, cell_size / -dir};
    return {0, kInf, kInf};
  }

  int col_, row_;
  Axis x_, y_;
  bool crossed_x_ = false;
};

}  // namespace marblebot
