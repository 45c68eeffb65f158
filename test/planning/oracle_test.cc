// The oracle (Lazy Theta* on the fine C-space grid) against an analytic shortest path,
// and Held–Karp against brute force.
#include "planning/oracle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>

#include "planning/held_karp.h"
#include "test/planning/small_maps.h"

namespace marblebot::planning {
namespace {

using testing::boxRows;
using testing::fill;
using testing::textMap;

// A 4 m square block centred in a 30 m × 20 m room; start and goal 12 m either side of
// its centre on its axis. For a disc of radius r the C-space obstacle is the square grown
// by r with rounded corners, so the shortest path is: tangent from the start to the arc
// of radius r around the near top corner, that arc, the top edge, then the mirror image.
double analyticAroundSquare(double half, double reach, double r) {
  const double dx = reach - half;  // start to the corner, along x
  const double d = std::hypot(dx, half);
  const double tangent = std::sqrt(d * d - r * r);
  const double theta = std::atan2(half, dx) + std::asin(r / d);  // tangent's climb angle
  return 2.0 * (tangent + r * theta) + 2.0 * half;
}

TEST(Oracle, AroundASquareBlockMatchesTheAnalyticLengthWithinHalfAPercent) {
  auto rows = boxRows(300, 200);  // 0.1 m cells
  fill(rows, 130, 80, 170, 120);  // 4 m block, centred at (15, 10)
  const GridMap map = textMap(rows, 0.1);
  const Vec2 start(3.0, 10.0);
  const Vec2 goal(27.0, 10.0);
  for (double r : {0.3, 0.6}) {
    const Oracle oracle(map, {r, 2, 0.5});
    const auto length = oracle.length(start, goal);
    ASSERT_TRUE(length);
    const double exact = analyticAroundSquare(2.0, 12.0, r);
    const double error = (*length - exact) / exact;
    std::printf("oracle radius %.1f: %.4f m, analytic %.4f m, error %+.3f %%\n", r, *length, exact,
                100.0 * error);
    EXPECT_LT(std::abs(error), 0.005);
    EXPECT_GT(*length, 24.0);  // not the straight line through the block
  }
}

TEST(Oracle, StraightWhereThereIsLineOfSightAndNoneThroughWalls) {
  auto rows = boxRows(100, 60);
  fill(rows, 48, 0, 52, 60);
  const GridMap map = textMap(rows, 0.1);
  const Oracle oracle(map, {0.3, 2, 0.5});
  const auto l = oracle.length({1.0, 1.0}, {4.0, 5.0});
  ASSERT_TRUE(l);
  EXPECT_NEAR(*l, 5.0, 1e-9);
  EXPECT_FALSE(oracle.length({1.0, 1.0}, {8.0, 5.0}));  // other side of a closed wall
  EXPECT_FALSE(oracle.length({1.0, 1.0}, {5.0, 3.0}));  // in the wall
  const auto many = oracle.lengthsFrom({1.0, 1.0}, {{4.0, 5.0}, {8.0, 5.0}, {1.0, 1.0}});
  ASSERT_EQ(many.size(), 3u);
  EXPECT_NEAR(many[0].value_or(-1), 5.0, 1e-9);
  EXPECT_FALSE(many[1]);
  EXPECT_NEAR(many[2].value_or(-1), 0.0, 1e-9);
}

// Lines of sight on a 1 m grid with no C-space margin, so the cells are the text's.
const OracleConfig kBareCells{0.0, 1, 0.1};

// A segment through the corner two wall cells share diagonally enters neither cell, but
// a disc could not pass: no line of sight. With both of them free it is one.
TEST(Oracle, NoLineOfSightThroughTheCornerOfTwoDiagonalWallCells) {
  auto rows = boxRows(8, 8);
  const Vec2 a(2.5, 2.5), b(5.5, 5.5);  // along y = x, through the corners (3, 3) and (4, 4)
  EXPECT_TRUE(Oracle(textMap(rows, 1.0), kBareCells).lineOfSight(a, b));
  rows[3][3] = '#';  // x in [3, 4), y in [4, 5)
  rows[4][4] = '#';  // x in [4, 5), y in [3, 4)
  EXPECT_FALSE(Oracle(textMap(rows, 1.0), kBareCells).lineOfSight(a, b));
  EXPECT_FALSE(Oracle(textMap(rows, 1.0), kBareCells).lineOfSight(b, a));
}

// Through a corner both side cells must be free: one wall cell beside the diagonal, on
// either side, blocks it, in both directions.
TEST(Oracle, OneWallCellBesideACornerBlocksTheDiagonal) {
  const Vec2 a(2.5, 2.5), b(5.5, 5.5);
  for (const auto& [row, col] : {std::pair{3, 3}, std::pair{4, 4}}) {
    auto rows = boxRows(8, 8);
    rows[row][col] = '#';
    const Oracle oracle(textMap(rows, 1.0), kBareCells);
    EXPECT_FALSE(oracle.lineOfSight(a, b)) << row << " " << col;
    EXPECT_FALSE(oracle.lineOfSight(b, a)) << row << " " << col;
  }
}

// A steep segment leaves its first column only after three rows: the wall cells beside
// its start, which it never enters, do not block it; a segment that does enter them is
// blocked. Both directions along x.
TEST(Oracle, ASteepLineOfSightPassesTheWallBesideItsStart) {
  auto rows = boxRows(8, 10);
  for (int r : {6, 7, 8}) rows[r][3] = '#';  // x in [3, 4), y in [1, 4)
  const Oracle right(textMap(rows, 1.0), kBareCells);
  EXPECT_TRUE(right.lineOfSight({2.5, 1.5}, {3.4, 7.5}));  // crosses x = 3 at y = 4.83
  EXPECT_TRUE(right.lineOfSight({3.4, 7.5}, {2.5, 1.5}));
  EXPECT_FALSE(right.lineOfSight({2.5, 1.5}, {4.5, 7.5}));  // crosses x = 3 at y = 3
  auto mirrored = boxRows(8, 10);
  for (int r : {6, 7, 8}) mirrored[r][4] = '#';  // x in [4, 5), y in [1, 4)
  const Oracle left(textMap(mirrored, 1.0), kBareCells);
  EXPECT_TRUE(left.lineOfSight({5.5, 1.5}, {4.6, 7.5}));
  EXPECT_TRUE(left.lineOfSight({4.6, 7.5}, {5.5, 1.5}));
  EXPECT_FALSE(left.lineOfSight({5.5, 1.5}, {3.5, 7.5}));
}

std::vector<std::vector<double>> euclidean(const std::vector<Vec2>& p) {
  std::vector<std::vector<double>> d(p.size(), std::vector<double>(p.size()));
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = 0; j < p.size(); ++j) d[i][j] = (p[i] - p[j]).norm();
  }
  return d;
}

TEST(Oracle, APointInAWallSnapsOnlyWithinTheSnapRadius) {
  // 1 m cells, no robot radius, a snap radius of one cell: a wall cell next to a free one
  // snaps to it; one whose only free cell is diagonal (sqrt(2) cells away) does not.
  const GridMap map = textMap({"#######",  //
                               "#.....#",  //
                               "#.....#",  //
                               "##....#",  //
                               "###...#",  //
                               "#######"},
                              1.0);
  const Oracle oracle(map, {0.0, 1, 1.0});
  const Vec2 goal(4.5, 4.5);
  ASSERT_TRUE(oracle.freeAt(goal));
  ASSERT_FALSE(oracle.freeAt({1.5, 2.5}));
  const auto beside = oracle.length({1.5, 2.5}, goal);  // wall; free cell 1 m east
  ASSERT_TRUE(beside);
  EXPECT_GE(*beside, std::hypot(2.0, 2.0) - 1e-9) << "from the free cell it snapped to";
  EXPECT_LT(*beside, 4.0);
  EXPECT_FALSE(oracle.length({1.5, 1.5}, goal)) << "its free cell is diagonal, beyond 1 m";
}

// A map free up to its edges, with no robot radius: every cell is free, the edge rows and
// columns included. Paths run along the first and last column and row, and a point just
// outside the map snaps to the edge cell beside it (outside the map is wall).
TEST(Oracle, WithNoRadiusTheMapsEdgeCellsAreFreeAndReached) {
  const GridMap map = textMap({".....",  //
                               ".....",  //
                               ".....",  //
                               "....."},
                              1.0);
  const Oracle oracle(map, {0.0, 1, 0.6});
  for (int c = 0; c < 5; ++c) {
    for (int r = 0; r < 4; ++r) EXPECT_TRUE(oracle.freeAt({c + 0.5, r + 0.5})) << c << ", " << r;
  }
  const auto along = [&](Vec2 a, Vec2 b) { return oracle.length(a, b).value_or(-1.0); };
  EXPECT_NEAR(along({0.5, 0.5}, {0.5, 3.5}), 3.0, 1e-9);  // the first column
  EXPECT_NEAR(along({4.5, 3.5}, {4.5, 0.5}), 3.0, 1e-9);  // the last column
  EXPECT_NEAR(along({0.5, 3.5}, {4.5, 3.5}), 4.0, 1e-9);  // the top row
  EXPECT_NEAR(along({4.5, 0.5}, {0.5, 0.5}), 4.0, 1e-9);  // the bottom row
  // Straight lines along each edge, and across the corners, see through.
  for (const auto& [a, b] : {std::pair<Vec2, Vec2>{{0.5, 0.5}, {0.5, 3.5}},
                             {{4.5, 3.5}, {4.5, 0.5}},
                             {{0.5, 3.5}, {4.5, 3.5}},
                             {{4.5, 0.5}, {0.5, 0.5}},
                             {{0.2, 0.2}, {4.8, 3.8}},
                             {{0.2, 3.8}, {4.8, 0.2}}}) {
    EXPECT_TRUE(oracle.lineOfSight(a, b)) << a.transpose() << " to " << b.transpose();
    EXPECT_TRUE(oracle.lineOfSight(b, a)) << b.transpose() << " to " << a.transpose();
  }
  // Out of the map on any side is into wall.
  for (const Vec2& outside : {Vec2(2.5, -0.5), Vec2(2.5, 4.5), Vec2(-0.5, 1.5), Vec2(5.5, 1.5)}) {
    EXPECT_FALSE(oracle.lineOfSight({2.5, 1.5}, outside)) << outside.transpose();
  }
  // Just outside each side: snapped to the edge cell 0.8 m away (the snap radius is 0.6 m
  // in cells: one cell), then along the map.
  EXPECT_NEAR(along({2.5, -0.3}, {2.5, 3.5}), 3.0, 1e-9);  // below
  EXPECT_NEAR(along({2.5, 4.3}, {2.5, 0.5}), 3.0, 1e-9);   // above
  EXPECT_NEAR(along({-0.3, 1.5}, {4.5, 1.5}), 4.0, 1e-9);  // left
  EXPECT_NEAR(along({5.3, 1.5}, {0.5, 1.5}), 4.0, 1e-9);   // right
  EXPECT_FALSE(oracle.length({2.5, -1.7}, {2.5, 3.5})) << "two cells below: beyond the snap";
}

TEST(HeldKarp, MatchesBruteForceOnEightPoints) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 50.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Vec2> points;
    for (int i = 0; i < 9; ++i) points.emplace_back(u(rng), u(rng));  // start + 8 marbles
    auto dist = euclidean(points);
    if (trial % 2) {
      // Asymmetric lengths too (the DP must not assume symmetry).
      for (auto& row : dist) {
        for (double& v : row) v *= 1.0 + 0.5 * u(rng) / 50.0;
      }
    }
    const Tour hk = heldKarp(dist);
    const Tour brute = bruteForceTour(dist);
    EXPECT_NEAR(hk.length, brute.length, 1e-6 * brute.length) << "trial " << trial;
    ASSERT_EQ(hk.order.size(), 8u);
    std::vector<int> sorted = hk.order;
    std::sort(sorted.begin(), sorted.end());
    for (int i = 0; i < 8; ++i) EXPECT_EQ(sorted[i], i + 1);
  }
}

// Where only one order visits every node (the others cross a missing edge), that order is
// the tour, however the nodes are numbered: here 0 → 3 → 1 → 2, of length 6.
TEST(HeldKarp, WhereOnlyOneOrderIsFiniteItIsTheTour) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> dist(4, std::vector<double>(4, inf));
  for (int i = 0; i < 4; ++i) dist[i][i] = 0.0;
  const auto edge = [&](int a, int b, double d) { dist[a][b] = dist[b][a] = d; };
  edge(0, 3, 1.0);
  edge(3, 1, 2.0);
  edge(1, 2, 3.0);
  const Tour tour = heldKarp(dist);
  EXPECT_EQ(tour.order, (std::vector<int>{3, 1, 2}));
  EXPECT_DOUBLE_EQ(tour.length, 6.0);
  EXPECT_DOUBLE_EQ(bruteForceTour(dist).length, 6.0);
}

TEST(HeldKarp, EdgeCases) {
  EXPECT_TRUE(heldKarp({{0.0}}).order.empty());
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(std::isinf(heldKarp({{0, inf}, {inf, 0}}).length));  // unreachable marble
  EXPECT_THROW(heldKarp(std::vector<std::vector<double>>(22, std::vector<double>(22, 1.0))),
               std::invalid_argument);
}

TEST(OracleTour, OnTheOracleLengthsAndAtTopSpeed) {
  auto rows = boxRows(100, 60);
  fill(rows, 48, 20, 52, 60);  // a wall open at its north end
  const GridMap map = textMap(rows, 0.1);
  const Oracle oracle(map, {0.3, 1, 0.5});
  const OracleTour t = oracleTour(oracle, {1.0, 1.0}, {{8.0, 1.0}, {3.0, 1.0}}, 1.2);
  EXPECT_EQ(t.tour.order, (std::vector<int>{2, 1}));  // the near one first
  EXPECT_NEAR(t.dist[0][2], 2.0, 1e-9);
  EXPECT_GT(t.dist[2][1], 8.0);  // over the wall's north end, not the 5 m straight line
  EXPECT_NEAR(t.time, t.tour.length / 1.2, 1e-9);
}

}  // namespace
}  // namespace marblebot::planning
