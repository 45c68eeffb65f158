// Small synthetic worlds built in code for the sensor tests, benchmark and pictures.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "common/grid_map.h"
#include "sim/scene.h"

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

// A synthetic building the size of the reference bigworld at 10 cm cells: 850 × 560
// cells (85 m × 56 m), an 8 × 6 grid of rooms with 20 cm walls, a 1.2 m door in every
// wall segment, and 40 square pillars; all from `seed`.
inline GridMap syntheticBuilding(unsigned seed) {
  constexpr int kWidth = 850, kHeight = 560, kWall = 2, kDoor = 12;
  std::vector<Cell> cells(static_cast<std::size_t>(kWidth) * kHeight, Cell::kFree);
  auto fill = [&](int c0, int r0, int c1, int r1) {  // half-open cell rectangle
    for (int r = std::max(r0, 0); r < std::min(r1, kHeight); ++r) {
      for (int c = std::max(c0, 0); c < std::min(c1, kWidth); ++c) {
        cells[static_cast<std::size_t>(r) * kWidth + c] = Cell::kOccupied;
      }
    }
  };
  auto clear = [&](int c0, int r0, int c1, int r1) {
    for (int r = std::max(r0, 0); r < std::min(r1, kHeight); ++r) {
      for (int c = std::max(c0, 0); c < std::min(c1, kWidth); ++c) {
        cells[static_cast<std::size_t>(r) * kWidth + c] = Cell::kFree;
      }
    }
  };
  std::mt19937 rng(seed);
  fill(0, 0, kWidth, kWall), fill(0, kHeight - kWall, kWidth, kHeight);
  fill(0, 0, kWall, kHeight), fill(kWidth - kWall, 0, kWidth, kHeight);
  constexpr int kCols = 8, kRows = 6;
  const int room_w = kWidth / kCols, room_h = kHeight / kRows;
  for (int i = 1; i < kCols; ++i) fill(i * room_w, 0, i * room_w + kWall, kHeight);
  for (int j = 1; j < kRows; ++j) fill(0, j * room_h, kWidth, j * room_h + kWall);
  // Doors: one per wall segment between two rooms, at a random place along it.
  for (int i = 1; i < kCols; ++i) {
    for (int j = 0; j < kRows; ++j) {
      const int r = j * room_h + kWall + static_cast<int>(rng() % (room_h - kDoor - 2 * kWall));
      clear(i * room_w, r, i * room_w + kWall, r + kDoor);
    }
  }
  for (int j = 1; j < kRows; ++j) {
    for (int i = 0; i < kCols; ++i) {
      const int c = i * room_w + kWall + static_cast<int>(rng() % (room_w - kDoor - 2 * kWall));
      clear(c, j * room_h, c + kDoor, j * room_h + kWall);
    }
  }
  for (int k = 0; k < 40; ++k) {
    const int size = 4 + static_cast<int>(rng() % 7);
    const int c = static_cast<int>(rng() % (kWidth - size)),
              r = static_cast<int>(rng() % (kHeight - size));
    fill(c, r, c + size, r + size);
  }
  return GridMap(kWidth, kHeight, 0.1, Vec2(-42.5, -28.0), std::move(cells));
}

// True when the disc (centre, radius) covers no wall cell.
inline bool discIsFree(const GridMap& grid, const Vec2& centre, double radius) {
  const double step = 0.5 * grid.resolution();
  for (double dx = -radius; dx <= radius; dx += step) {
    for (double dy = -radius; dy <= radius; dy += step) {
      if (dx * dx + dy * dy <= radius * radius && !grid.isFree(centre + Vec2(dx, dy))) {
        return false;
      }
    }
  }
  return true;
}

// `count` marbles of `radius` at random places where they touch no wall, from `seed`.
inline std::vector<SceneMarble> randomMarbles(const GridMap& grid, int count, double radius,
                                              unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(grid.origin().x(),
                                            grid.origin().x() + grid.widthMetres());
  std::uniform_real_distribution<double> uy(grid.origin().y(),
                                            grid.origin().y() + grid.heightMetres());
  std::vector<SceneMarble> marbles;
  while (static_cast<int>(marbles.size()) < count) {
    const Vec2 p(ux(rng), uy(rng));
    if (!discIsFree(grid, p, radius + 0.05)) continue;
    bool apart = true;
    for (const SceneMarble& m : marbles) apart = apart && (m.position - p).norm() > 2.2 * radius;
    if (apart) marbles.push_back({static_cast<int>(marbles.size()), p, radius});
  }
  return marbles;
}

}  // namespace marblebot::sim::testing
