#include "common/grid_map.h"

#include <gtest/gtest.h>

#include <limits>

#include "common/clearance.h"

namespace marblebot {
namespace {

// 4 x 3 map, 0.5 m cells, lower-left corner at (-1, -0.75): the image centre is (0, 0).
GridMap smallMap() {
  std::vector<Cell> cells(12, Cell::kFree);
  cells[0] = Cell::kOccupied;  // top-left pixel
  return GridMap(4, 3, 0.5, Vec2{-1.0, -0.75}, cells);
}

TEST(GridMap, PixelCentresFollowTheMapServerConvention) {
  const GridMap map = smallMap();
  // x = origin_x + (col + 0.5) s, y = origin_y + (H - row - 0.5) s
  EXPECT_EQ(map.pixelCentre({0, 0}), Vec2(-0.75, 0.5));
  EXPECT_EQ(map.pixelCentre({3, 2}), Vec2(0.75, -0.5));
}

TEST(GridMap, WorldToPixelInvertsPixelCentre) {
  const GridMap map = smallMap();
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 4; ++col) {
      EXPECT_EQ(map.worldToPixel(map.pixelCentre({col, row})), (Pixel{col, row}));
    }
  }
}

TEST(GridMap, OutsideTheImageIsWall) {
  const GridMap map = smallMap();
  EXPECT_TRUE(map.isOccupied(Vec2{-0.9, 0.7}));
  EXPECT_TRUE(map.isFree(Vec2{0.1, 0.1}));
  EXPECT_TRUE(map.isOccupied(Vec2{5.0, 0.0}));
  EXPECT_TRUE(map.isOccupied(Vec2{0.0, -0.76}));
  EXPECT_EQ(map.countCells(Cell::kOccupied), 1u);
}

// Points far outside or not finite (garbage positions from messages; found by
// fuzz_learner_messages at -6e263 m) are walls, and map to pixels without an overflowing
// conversion (UBSan in build-asan).
TEST(GridMap, FarOutsideAndNotFiniteAreWall) {
  const GridMap map = smallMap();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Vec2& p : {Vec2{-6e263, 0.0}, Vec2{0.0, 1e300}, Vec2{nan, 0.0}, Vec2{0.0, nan},
                        Vec2{std::numeric_limits<double>::infinity(), 0.0}}) {
    EXPECT_TRUE(map.isOccupied(p)) << p.transpose();
    const Pixel px = map.worldToPixel(p);
    EXPECT_FALSE(px.col >= 0 && px.col < 4 && px.row >= 0 && px.row < 3) << p.transpose();
  }
}

// A grid has at least one cell, a positive resolution and one cell value per cell.
TEST(GridMap, AnEmptyOrInconsistentGridIsRefused) {
  EXPECT_THROW(GridMap(0, 3, 0.1, Vec2::Zero(), {}), std::exception);
  EXPECT_THROW(GridMap(3, 0, 0.1, Vec2::Zero(), {}), std::exception);
  EXPECT_THROW(GridMap(1, 1, 0.0, Vec2::Zero(), {Cell::kFree}), std::exception);
  EXPECT_THROW(GridMap(2, 1, 0.1, Vec2::Zero(), {Cell::kFree}), std::exception);
  EXPECT_NO_THROW(GridMap(1, 1, 0.1, Vec2::Zero(), {Cell::kFree}));
}

TEST(Clearance, MeasuresDistanceToTheNearestWallEdge) {
  // 9 x 9 free map at 1 m/px: the centre cell is 4.5 m from the outside wall's edge... minus
  // the half cell: the centre of cell (4, 4) is 4.5 m from the image border.
  GridMap map(9, 9, 1.0, Vec2{0, 0}, std::vector<Cell>(81, Cell::kFree));
  const cv::Mat c = clearanceMetres(map);
  EXPECT_NEAR(c.at<float>(4, 4), 4.5, 1e-4);
  EXPECT_NEAR(c.at<float>(0, 4), 0.5, 1e-4);
  EXPECT_NEAR(clearanceAt(c, map, Vec2{4.5, 4.5}), 4.5, 1e-4);
  EXPECT_EQ(clearanceAt(c, map, Vec2{-1, 4.5}), 0.0);
}

}  // namespace
}  // namespace marblebot
