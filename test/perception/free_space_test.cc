// Free-space sampling of the evaluations (tools/eval/free_space.h).
#include "tools/eval/free_space.h"

#include <gtest/gtest.h>

#include <cmath>

namespace marblebot::perception::eval {
namespace {

// A walled rectangle of w × h free cells inside a one-cell border, origin (0, 0).
World room(int w, int h, double resolution) {
  std::vector<Cell> cells;
  for (int row = 0; row < h + 2; ++row)
    for (int col = 0; col < w + 2; ++col)
      cells.push_back(row == 0 || col == 0 || row == h + 1 || col == w + 1 ? Cell::kOccupied
                                                                           : Cell::kFree);
  World world;
  world.source = "room.yaml";
  world.grid = GridMap(w + 2, h + 2, resolution, Vec2(0, 0), cells);
  return world;
}

TEST(FreeSpace, AtAWallOnACoarseGridTheBandWidensToTheFirstClearanceLevel) {
  // 0.7056 m cells in a rectangular room: clearances are (d − 0.5) × 0.7056 for whole cell
  // distances d, so nothing lies in [0.501, 0.52]; the next level above is d = 2.
  const World world = room(12, 8, 0.7056);
  const FreeSpace free(world);
  const ClearanceBand band = free.wallBand(0.5);
  EXPECT_NEAR(band.lo, 0.501, 1e-12);
  EXPECT_NEAR(band.hi, 1.5 * 0.7056, 1e-6);
  std::mt19937_64 rng(3);
  const Vec2 centre(4.0, 3.0);
  for (int k = 0; k < 200; ++k) {
    const auto p = free.sample(rng, band.lo, band.hi, &centre, 8.0);
    ASSERT_TRUE(p);
    EXPECT_LE((*p - centre).norm(), 8.0);
    EXPECT_GE(free.clearance(*p), band.lo);
    EXPECT_LE(free.clearance(*p), band.hi);
  }
}

TEST(FreeSpace, TheWallBandStaysNarrowWhereCellsHaveIt) {
  // A one-cell post at 0.1 m: cells √32 cells from its centre have clearance
  // (√32 − 0.5) × 0.1 = 0.5157 m, inside [0.501, 0.52].
  World world = room(60, 40, 0.1);
  std::vector<Cell> cells = world.grid.cells();
  cells[static_cast<std::size_t>(20 * 62 + 30)] = Cell::kOccupied;
  world.grid = GridMap(62, 42, 0.1, Vec2(0, 0), cells);
  const FreeSpace free(world);
  const ClearanceBand band = free.wallBand(0.5);
  EXPECT_NEAR(band.hi, 0.52, 1e-12);
  std::mt19937_64 rng(4);
  const auto p = free.sample(rng, band.lo, band.hi);
  ASSERT_TRUE(p);
  EXPECT_NEAR((*p - Vec2(3.05, 2.15)).norm(), 0.5657, 0.08);  // beside the post
  // A room without such a cell: the band widens to the next level, d = 11 at 0.05 m.
  const World plain_room = room(100, 60, 0.05);
  const FreeSpace plain(plain_room);
  EXPECT_NEAR(plain.wallBand(0.5).hi, 10.5 * 0.05, 1e-6);
}

TEST(FreeSpace, SamplesAreUniformOverTheCellsThatQualify) {
  // Clearance ≥ 1 m in a 6 × 4 m room at 0.1 m: the inner 4 × 2 m. Left and right halves
  // of it get half the draws each, and no draw lies outside it.
  const World world = room(60, 40, 0.1);
  const FreeSpace free(world);
  std::mt19937_64 rng(5);
  int left = 0, n = 4000;
  for (int k = 0; k < n; ++k) {
    const auto p = free.sample(rng, 1.0, 1e9);
    ASSERT_TRUE(p);
    EXPECT_GE(free.clearance(*p), 1.0);
    EXPECT_GT(p->x(), 1.0);
    EXPECT_LT(p->x(), 5.2);
    left += p->x() < 3.1;
  }
  EXPECT_NEAR(double(left) / n, 0.5, 0.03);
}

TEST(FreeSpace, NearAPointOnlyItsDisc) {
  const World world = room(200, 200, 0.1);
  const FreeSpace free(world);
  std::mt19937_64 rng(7);
  const Vec2 centre(3.0, 3.0);
  double far = 0.0;
  for (int k = 0; k < 500; ++k) {
    const auto p = free.sample(rng, 0.55, 1e9, &centre, 2.0);
    ASSERT_TRUE(p);
    far = std::max(far, (*p - centre).norm());
  }
  EXPECT_LE(far, 2.0);
  EXPECT_GT(far, 1.8);  // it reaches the rim
  // No qualifying cell near the point: none, quickly.
  const Vec2 corner(0.15, 0.15);
  EXPECT_FALSE(free.sample(rng, 5.0, 1e9, &corner, 1.0));
}

TEST(FreeSpace, ABandNoCellHasIsAnErrorNamingTheWorld) {
  const World world = room(20, 20, 0.1);
  const FreeSpace free(world);
  std::mt19937_64 rng(1);
  try {
    free.sample(rng, 5.0, 1e9);
    FAIL() << "no cell has 5 m of clearance";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("room.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[5, "), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace marblebot::perception::eval
