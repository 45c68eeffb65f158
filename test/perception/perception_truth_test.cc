// The ground truth that scores the perception evaluation (tools/eval/perception_truth.h).
// The wall lines themselves: wall_truth_test.cc.
#include "tools/eval/perception_truth.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace marblebot::perception::eval {
namespace {

// 6 × 4 cells of 0.5 m, origin (−1, −1); row 0 is the top of the image (y = 1).
// Occupied: the border, and one cell inside at column 3, row 1.
GridMap testGrid() {
  const int w = 6, h = 4;
  std::vector<Cell> cells(w * h, Cell::kFree);
  for (int row = 0; row < h; ++row)
    for (int col = 0; col < w; ++col)
      if (row == 0 || col == 0 || row == h - 1 || col == w - 1 || (col == 3 && row == 1))
        cells[row * w + col] = Cell::kOccupied;
  return GridMap(w, h, 0.5, Vec2(-1.0, -1.0), cells);
}

TEST(PerceptionTruth, MatchesWallWithinTolerances) {
  Line wall;
  wall.r = 2.0;
  wall.alpha = 0.3;
  Line l = wall;
  l.r = 2.04;
  l.alpha = 0.3 + 0.03;
  EXPECT_TRUE(matchesWall(l, wall, 0.05, 0.035));
  EXPECT_FALSE(matchesWall(l, wall, 0.03, 0.035));
  EXPECT_FALSE(matchesWall(l, wall, 0.05, 0.02));
  // Through the origin the normal may flip.
  Line through;
  through.r = 0.01;
  through.alpha = 0.3 + M_PI;
  Line near;
  near.r = 0.02;
  near.alpha = 0.3;
  EXPECT_TRUE(matchesWall(through, near, 0.05, 0.035));
}

TEST(PerceptionTruth, WallCornersOfTheTestGrid) {
  const GridMap g = testGrid();
  const std::vector<Vec2> corners = wallCorners(g);
  auto has = [&](double x, double y) {
    return std::any_of(corners.begin(), corners.end(),
                       [&](const Vec2& c) { return (c - Vec2(x, y)).norm() < 1e-9; });
  };
  // The inner room's four concave corners: x ∈ {−0.5, 1.5}, y ∈ {−0.5, 0.5}.
  EXPECT_TRUE(has(-0.5, -0.5));
  EXPECT_TRUE(has(1.5, 0.5));
  EXPECT_TRUE(has(-0.5, 0.5));
  EXPECT_TRUE(has(1.5, -0.5));
  // The pillar (column 3, row 1: x 0.5..1, y 0..0.5) joins the top wall: its two lower
  // corners are convex corners; where it meets the wall, concave ones.
  EXPECT_TRUE(has(0.5, 0.0));
  EXPECT_TRUE(has(1.0, 0.0));
  EXPECT_TRUE(has(0.5, 0.5));
  EXPECT_TRUE(has(1.0, 0.5));
  // A point on a straight wall is no corner.
  EXPECT_FALSE(has(0.0, -0.5));
  EXPECT_FALSE(has(-0.5, 0.0));
}

TEST(PerceptionTruth, ClassifyHitsOnMarblesAndWalls) {
  const GridMap g = testGrid();
  const std::vector<TruthMarble> marbles{{7, Vec2(0.0, 0.0), 0.3}};
  const std::vector<Vec2> hits{Vec2(0.3, 0.0),  Vec2(0.0, -0.3 + 0.005),  // on the marble
                               Vec2(-0.5, 0.2), Vec2(-0.5, -0.2),         // wall x = −0.5
                               Vec2(0.2, -0.5),                           // wall y = −0.5
                               Vec2(1.2, 0.1)};                           // nowhere
  const WallTruth walls(g);
  const HitTruth t = classifyHits(walls, hits, marbles);
  EXPECT_EQ(t.marble_beams.at(7), 2);
  ASSERT_EQ(t.wall_hits.size(), 2u);
  // Two hits on the wall x = −0.5 (normal form r = 0.5, α = π), one on y = −0.5.
  int on_x = 0, on_y = 0;
  for (const auto& [id, wall_hits] : t.wall_hits) {
    const Line& line = walls.walls()[static_cast<std::size_t>(id)].line;
    EXPECT_NEAR(line.r, 0.5, 1e-9);
    if (std::abs(std::cos(line.alpha)) > 0.99) on_x += static_cast<int>(wall_hits.size());
    if (std::abs(std::sin(line.alpha)) > 0.99) on_y += static_cast<int>(wall_hits.size());
  }
  EXPECT_EQ(on_x, 2);
  EXPECT_EQ(on_y, 1);
}

TEST(PerceptionTruth, AHitOnAMarbleAgainstAWallCountsForTheMarbleOnly) {
  const GridMap g = testGrid();
  // A marble touching the wall x = −0.5: the contact point lies on both.
  const std::vector<TruthMarble> marbles{{1, Vec2(-0.2, 0.1), 0.3}};
  const HitTruth t = classifyHits(WallTruth(g), {Vec2(-0.5, 0.1)}, marbles);
  EXPECT_EQ(t.marble_beams.at(1), 1);
  EXPECT_TRUE(t.wall_hits.empty());
}

}  // namespace
}  // namespace marblebot::perception::eval
