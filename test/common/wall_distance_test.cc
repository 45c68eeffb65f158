// common/wall_distance.h: exact distances to the nearest non-free cell square, and the
// bounded query against a brute-force search over the whole map.
#include "common/wall_distance.h"

#include <gtest/gtest.h>

#include <random>

#include "common/rng.h"
#include "common/world.h"

namespace marblebot {
namespace {

// 10 × 10 cells of 1 m, origin (0, 0), one wall cell at column 7, row 2 (x 7..8, y 7..8).
GridMap oneWall() {
  std::vector<Cell> cells(100, Cell::kFree);
  cells[2 * 10 + 7] = Cell::kOccupied;
  return GridMap(10, 10, 1.0, Vec2(0, 0), cells);
}

TEST(WallDistance, ExactToTheNearestCellSquareAndTheMapEdge) {
  const GridMap grid = oneWall();
  EXPECT_NEAR(distanceToObstacle(grid, {5.0, 7.5}, 20.0), 2.0, 1e-12) << "to the wall cell's face";
  EXPECT_NEAR(distanceToObstacle(grid, {6.0, 6.0}, 20.0), std::sqrt(2.0), 1e-12) << "its corner";
  EXPECT_NEAR(distanceToObstacle(grid, {1.0, 5.0}, 20.0), 1.0, 1e-12) << "outside is wall";
  EXPECT_EQ(distanceToObstacle(grid, {7.5, 7.5}, 20.0), 0.0) << "inside the wall";
  EXPECT_EQ(distanceToObstacle(grid, {5.0, 5.0}, 2.0), 2.0) << "capped at max_distance";
  const WallDistance walls(grid);
  EXPECT_NEAR(walls.at({5.0, 7.5}), 2.0, 1e-12);
  EXPECT_EQ(walls.at({7.5, 7.5}), 0.0);
  EXPECT_EQ(walls.at({-1.0, 5.0}), 0.0) << "outside the map";
}

TEST(WallDistance, TheBoundedQueryEqualsTheUnboundedOneOnAProjectWorld) {
  const World world = loadWorld(std::string(MARBLEBOT_SOURCE_DIR) + "/worlds/smallworld.yaml");
  const WallDistance walls(world.grid);
  std::mt19937_64 rng(5);
  const double diagonal = std::hypot(world.grid.widthMetres(), world.grid.heightMetres());
  int free = 0;
  for (int i = 0; i < 300; ++i) {
    const Vec2 p = world.grid.origin() + Vec2(uniform(rng, 0, world.grid.widthMetres()),
                                              uniform(rng, 0, world.grid.heightMetres()));
    if (!world.grid.isFree(p)) continue;
    ++free;
    const double full = distanceToObstacle(world.grid, p, diagonal);
    ASSERT_NEAR(walls.at(p), full, 1e-12) << p.transpose();
    ASSERT_NEAR(walls.coarse(p), full, 1.5 * world.grid.resolution());
  }
  EXPECT_GT(free, 100);
  EXPECT_TRUE(walls.lineClear(Vec2(0, 0), Vec2(0.01, 0), 0.0));
}

}  // namespace
}  // namespace marblebot
