// common/grid_traversal.h: the cells a ray crosses, in order, with the distances at which
// it enters them, against hand-worked cases.
#include "common/grid_traversal.h"

#include <gtest/gtest.h>

#include <utility>
#include <vector>

namespace marblebot {
namespace {

std::vector<std::pair<int, int>> cellsUntil(GridRay ray, double max_distance) {
  std::vector<std::pair<int, int>> cells{{ray.col(), ray.row()}};
  while (ray.nextDistance() <= max_distance) {
    ray.step();
    cells.emplace_back(ray.col(), ray.row());
  }
  return cells;
}

TEST(GridRay, AxisAlignedRaysStepOneAxisAtCellSize) {
  GridRay ray(Vec2(0.5, 0.5), Vec2(1, 0), 0.1);  // metres: cells of 0.1 m
  EXPECT_NEAR(ray.nextDistance(), 0.05, 1e-12);
  EXPECT_NEAR(ray.step(), 0.05, 1e-12);
  EXPECT_TRUE(ray.crossedX());
  EXPECT_EQ(ray.col(), 1);
  EXPECT_NEAR(ray.step(), 0.15, 1e-12);
  EXPECT_EQ(ray.col(), 2);
  EXPECT_EQ(ray.row(), 0);
  GridRay down(Vec2(0.5, 0.25), Vec2(0, -1), 1.0);
  EXPECT_NEAR(down.step(), 0.25, 1e-12);
  EXPECT_FALSE(down.crossedX());
  EXPECT_EQ(down.row(), -1);
}

TEST(GridRay, ADiagonalVisitsTheCellsItCrosses) {
  // From (0.2, 0.5) to (2.6, 1.8), cell size 1, distance = fraction of the segment.
  const Vec2 a(0.2, 0.5), b(2.6, 1.8);
  const auto cells = cellsUntil(GridRay(a, b - a, 1.0), 1.0);
  const std::vector<std::pair<int, int>> expected{{0, 0}, {1, 0}, {1, 1}, {2, 1}};
  EXPECT_EQ(cells, expected);
  // Entering column 1 at x = 1: fraction (1 − 0.2) / 2.4 = 1/3.
  GridRay ray(a, b - a, 1.0);
  EXPECT_NEAR(ray.step(), 1.0 / 3.0, 1e-12);
  EXPECT_TRUE(ray.crossedX());
}

TEST(GridRay, ThroughACornerTheRowStepsFirstAndAZeroRayNeverMoves) {
  GridRay ray(Vec2(0.5, 0.5), Vec2(1, 1), 1.0);
  ray.step();
  EXPECT_EQ(std::make_pair(ray.col(), ray.row()), std::make_pair(0, 1));
  ray.step();
  EXPECT_EQ(std::make_pair(ray.col(), ray.row()), std::make_pair(1, 1));
  GridRay still(Vec2(3.5, -2.5), Vec2(0, 0), 1.0);
  EXPECT_TRUE(std::isinf(still.nextDistance()));
  EXPECT_EQ(still.col(), 3);
  EXPECT_EQ(still.row(), -3);
}

}  // namespace
}  // namespace marblebot
