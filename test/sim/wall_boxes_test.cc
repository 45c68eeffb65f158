#include "sim/wall_boxes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "common/world.h"

namespace marblebot::sim {
namespace {

// Every occupied cell is covered exactly once, and nothing else is covered.
void expectExactCover(const GridMap& grid, const std::vector<CellRect>& rects) {
  std::vector<int> cover(static_cast<std::size_t>(grid.width()) * grid.height(), 0);
  for (const auto& r : rects) {
    ASSERT_GE(r.cols, 1);
    ASSERT_GE(r.rows, 1);
    for (int row = r.row; row < r.row + r.rows; ++row) {
      for (int col = r.col; col < r.col + r.cols; ++col) {
        ASSERT_TRUE(grid.contains({col, row}));
        ++cover[static_cast<std::size_t>(row) * grid.width() + col];
      }
    }
  }
  for (int row = 0; row < grid.height(); ++row) {
    for (int col = 0; col < grid.width(); ++col) {
      const int n = cover[static_cast<std::size_t>(row) * grid.width() + col];
      const bool wall = grid.at(Pixel{col, row}) == Cell::kOccupied;
      ASSERT_EQ(n, wall ? 1 : 0) << "cell " << col << "," << row;
    }
  }
}

GridMap randomGrid(std::uint64_t seed, int w, int h, double p_wall) {
  std::mt19937_64 rng(seed);
  std::vector<Cell> cells(static_cast<std::size_t>(w) * h);
  for (auto& c : cells) {
    const double u = static_cast<double>(rng() >> 11) / 9007199254740992.0;
    c = u < p_wall ? Cell::kOccupied : (u < p_wall + 0.05 ? Cell::kUnknown : Cell::kFree);
  }
  return GridMap(w, h, 0.5, Vec2{-3.0, 2.0}, std::move(cells));
}

TEST(WallBoxesTest, CoversExactlyTheOccupiedCellsOfRandomGrids) {
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const GridMap grid = randomGrid(seed, 37, 23, 0.2 + 0.01 * static_cast<double>(seed));
    expectExactCover(grid, mergeWallCells(grid));
  }
}

TEST(WallBoxesTest, AFullRowAndColumnAreTwoOrThreeBoxes) {
  std::vector<Cell> cells(10 * 6, Cell::kFree);
  for (int col = 0; col < 10; ++col) cells[2 * 10 + col] = Cell::kOccupied;
  for (int row = 0; row < 6; ++row) cells[row * 10 + 7] = Cell::kOccupied;
  const GridMap grid(10, 6, 1.0, Vec2::Zero(), cells);
  const auto rects = mergeWallCells(grid);
  expectExactCover(grid, rects);
  EXPECT_LE(rects.size(), 3u);
}

TEST(WallBoxesTest, BoxesSitOnTheirCells) {
  std::vector<Cell> cells(4 * 3, Cell::kFree);
  cells[0] = Cell::kOccupied;  // top-left cell: north-west corner of the map
  const GridMap grid(4, 3, 0.5, Vec2{1.0, 2.0}, cells);
  const auto rects = mergeWallCells(grid);
  ASSERT_EQ(rects.size(), 1u);
  const WallBox box = toWallBox(grid, rects[0]);
  EXPECT_DOUBLE_EQ(box.cx, 1.25);
  EXPECT_DOUBLE_EQ(box.cy, 2.0 + 1.5 - 0.25);
  EXPECT_DOUBLE_EQ(box.sx, 0.5);
  EXPECT_DOUBLE_EQ(box.sy, 0.5);
  const Vec2 centre = grid.pixelCentre({0, 0});
  EXPECT_DOUBLE_EQ(centre.x(), box.cx);
  EXPECT_DOUBLE_EQ(centre.y(), box.cy);
}

bool inBox(const WallBox& b, const Vec2& p) {
  return std::abs(p.x() - b.cx) < 0.5 * b.sx && std::abs(p.y() - b.cy) < 0.5 * b.sy;
}

// The four border boxes close the map all round, corners included: every point of a band
// `thickness` wide outside the map lies in one of them, and no point inside it does.
TEST(WallBoxesTest, BorderBoxesCloseTheMapAllRound) {
  const GridMap grid(4, 3, 0.5, Vec2{1.0, 2.0}, std::vector<Cell>(12, Cell::kFree));
  const double t = 0.8;
  const auto boxes = borderBoxes(grid, t);
  ASSERT_EQ(boxes.size(), 4u);
  auto covered = [&](const Vec2& p) {
    return std::any_of(boxes.begin(), boxes.end(), [&](const WallBox& b) { return inBox(b, p); });
  };
  const double x0 = grid.origin().x(), y0 = grid.origin().y();  // the map, 2 m x 1.5 m
  const double x1 = x0 + grid.widthMetres(), y1 = y0 + grid.heightMetres();
  for (double x = x0 - t + 0.05; x < x1 + t; x += 0.1) {
    for (double y = y0 - t + 0.05; y < y1 + t; y += 0.1) {
      const bool inside = x > x0 && x < x1 && y > y0 && y < y1;
      EXPECT_EQ(covered({x, y}), !inside) << x << " " << y;
    }
  }
}

TEST(WallBoxesTest, ReferenceBigworldMergesIntoFewBoxes) {
  const std::string path =
      std::string(MARBLEBOT_SHARED_DIR) + "/reference-worlds/bigworld_floor_plan.png";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no reference worlds at " << path;
  const World world = loadWorld(path);
  const auto rects = mergeWallCells(world.grid);
  expectExactCover(world.grid, rects);
  const auto walls = world.grid.countCells(Cell::kOccupied);
  EXPECT_LT(rects.size() * 4, walls) << rects.size() << " boxes for " << walls << " cells";
}

}  // namespace
}  // namespace marblebot::sim
