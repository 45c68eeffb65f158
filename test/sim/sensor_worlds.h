// Small synthetic worlds built in code for the sensor tests, benchmark and pictures.
#pragma once

#include <functional>
#include <vector>

#include "common/grid_map.h"

namespace marblebot::sim::testing {

// A grid whose cell is a wall when `wall(x, y)` holds at the cell's centre.
inline GridMap makeGrid(int width, int height, double resolution, Vec2 origin,
                        const std::function<bool(double, double)>& wall) {
  std::vector<Cell> cells(static_cast<std::size_t>(width) * height, Cell::kFree);
  GridMap probe(width, height, resolution, origin, cells);
  for (int row = 0; row < height; ++row) {
    for (int col = 0; col < width; ++col) {
      const Vec2 c = probe.pixelCentre({col, row});
      if (wall(c.x(), c.y())) cells[static_cast<std::size_t>(row) * width + col] = Cell::kOccupied;
    }
  }
  return GridMap(width, height, resolution, origin, std::move(cells));
}

// An axis-aligned rectangle in the world plane.
struct Box {
  double x0, y0, x1, y1;
  bool contains(double x, double y) const { return x > x0 && x < x1 && y > y0 && y < y1; }
};

}  // namespace marblebot::sim::testing
