// The model-based planners (A* on the clearance-weighted grid and the skeleton roadmap)
// against the oracle on small maps, their closest approach, and every failure status.
#include "planning/path_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "planning/oracle.h"
#include "test/planning/small_maps.h"

namespace marblebot::planning {
namespace {

using testing::boxRows;
using testing::fill;
using testing::textMap;

// 20 m × 12 m at 0.1 m: a wall across the middle with a 2 m gap near its north end, and a
// 2 m square block in the east half.
GridMap wallWithGap() {
  auto rows = boxRows(200, 120);
  fill(rows, 95, 0, 105, 120);
  fill(rows, 95, 15, 105, 35, '.');
  fill(rows, 140, 50, 160, 70);
  return textMap(rows, 0.1);
}

PlannerConfig config(PlannerKind kind) {
  PlannerConfig c;
  c.kind = kind;
  c.robot_radius = 0.5;
  c.comfort_clearance = 1.0;
  return c;
}

class PlannerKinds : public ::testing::TestWithParam<PlannerKind> {};

TEST_P(PlannerKinds, PathIsNearTheOracleAndKeepsItsClearance) {
  const GridMap map = wallWithGap();
  const auto planner = makePathPlanner(map, config(GetParam()));
  const Oracle oracle(map, {0.3, 2, 0.5});
  const std::vector<std::pair<Vec2, Vec2>> queries = {
      {{3.0, 3.0}, {17.0, 3.0}}, {{3.0, 10.0}, {18.0, 9.0}}, {{12.0, 2.0}, {18.5, 10.5}}};
  for (const auto& [a, b] : queries) {
    const Path path = planner->plan(a, b);
    ASSERT_TRUE(path.ok()) << path.reason;
    EXPECT_EQ(path.points.front(), a);
    EXPECT_EQ(path.points.back(), b);
    const auto shortest = oracle.length(a, b);
    ASSERT_TRUE(shortest);
    // Longer than the shortest path for a 0.3 m robot (it keeps 0.5 m and prefers 1 m),
    // but not by much: A* within 10 %, the roadmap (which must reach the skeleton first)
    // within 30 % (measured: docs/planning.md).
    EXPECT_GE(path.length, *shortest - 0.05);
    const double bound = GetParam() == PlannerKind::kAStar ? 1.1 : 1.3;
    EXPECT_LE(path.length, bound * *shortest)
        << "from " << a.transpose() << " to " << b.transpose();
    // Closest approach: never nearer a wall than the robot radius (sampled along every
    // segment on the distance map; its cells are exact to half a cell).
    EXPECT_GE(path.min_clearance, 0.5 - 0.05);
    EXPECT_GE(planner->clearance(path.points[path.points.size() / 2]), 0.45);
  }
}

TEST_P(PlannerKinds, SaysWhyThereIsNoPath) {
  auto rows = boxRows(100, 60);
  fill(rows, 48, 0, 52, 60);  // a closed wall: west and east halves do not meet
  const GridMap map = textMap(rows, 0.1);
  const auto planner = makePathPlanner(map, config(GetParam()));
  Path p = planner->plan({2.0, 3.0}, {8.0, 3.0});
  EXPECT_EQ(p.status, PlanStatus::kUnreachable) << p.reason;
  EXPECT_NE(p.reason.find("goal (8.00, 3.00)"), std::string::npos) << p.reason;
  EXPECT_TRUE(p.points.empty());
  p = planner->plan({2.0, 3.0}, {5.0, 3.0});  // inside the wall
  EXPECT_EQ(p.status, PlanStatus::kGoalInWall) << p.reason;
  p = planner->plan({2.0, 3.0}, {0.35, 3.0});        // free, but too close to the wall to fit ...
  EXPECT_EQ(p.status, PlanStatus::kOk) << p.reason;  // ... within snap_radius: moved off it
  EXPECT_GE(planner->clearance(p.points.back()), 0.5);
  p = planner->plan({5.0, 3.0}, {2.0, 3.0});
  EXPECT_EQ(p.status, PlanStatus::kStartInWall) << p.reason;
  p = planner->plan({2.0, 3.0}, {20.0, 3.0});
  EXPECT_EQ(p.status, PlanStatus::kOutsideMap) << p.reason;
}

TEST_P(PlannerKinds, GoalInANarrowGapIsAWallForThisRadius) {
  auto rows = boxRows(100, 60);
  fill(rows, 48, 0, 52, 60);
  fill(rows, 48, 28, 52, 34, '.');  // a 0.6 m gap: too narrow for 2 × 0.5 m
  const GridMap map = textMap(rows, 0.1);
  const auto planner = makePathPlanner(map, config(GetParam()));
  EXPECT_EQ(planner->plan({2.0, 3.0}, {8.0, 3.0}).status, PlanStatus::kUnreachable);
  const Path p = planner->plan({2.0, 3.0}, {5.0, 2.9});
  EXPECT_EQ(p.status, PlanStatus::kGoalInWall) << p.reason;
}

TEST_P(PlannerKinds, AGapTooNarrowForTheRobotIsNotAShortcut) {
  // A wall with a 0.8 m gap in the middle (too narrow for 2 × 0.5 m) and a 2 m one at
  // its north end: the path must go the long way.
  auto rows = boxRows(100, 100);
  fill(rows, 48, 0, 52, 100);
  fill(rows, 48, 46, 52, 54, '.');
  fill(rows, 48, 2, 52, 22, '.');
  const GridMap map = textMap(rows, 0.1);
  const auto planner = makePathPlanner(map, config(GetParam()));
  const Path p = planner->plan({2.0, 5.0}, {8.0, 5.0});
  ASSERT_TRUE(p.ok()) << p.reason;
  EXPECT_GE(p.min_clearance, 0.45);
  EXPECT_GT(p.length, 8.0);  // up to the north gap and back down, not 6 m straight
}

// A coarse map (1 m cells) free up to its edges, with no border: outside the image is
// wall, so the edge cells' centres keep 0.5 m, enough for a 0.3 m robot. The only way
// from the south row to the north row is the first column (then, mirrored, the last),
// which the path must take.
TEST_P(PlannerKinds, OnACoarseMapThePathRunsAlongTheMapsEdgeColumn) {
  PlannerConfig c = config(GetParam());
  c.robot_radius = c.preferred_radius = 0.3;
  c.comfort_clearance = 0.3;
  for (const bool mirrored : {false, true}) {
    std::vector<std::string> rows = {"......", ".#####", ".#####", ".#####", "......"};
    if (mirrored) {
      for (auto& row : rows) std::reverse(row.begin(), row.end());
    }
    const GridMap map = textMap(rows, 1.0);
    const auto planner = makePathPlanner(map, c);
    const double x = mirrored ? 1.5 : 4.5;
    const Path path = planner->plan({x, 0.5}, {x, 4.5});
    ASSERT_TRUE(path.ok()) << path.reason << (mirrored ? " (mirrored)" : "");
    // Along the row, up the column, back: 12 m, less what its corners cut (each diagonal
    // through a corner cell saves 2 − √2 m).
    EXPECT_GT(path.length, 12.0 - 2.0 * (2.0 - std::sqrt(2.0)) - 0.05);
    EXPECT_LT(path.length, 12.5);
    const auto [west, east] =
        std::minmax_element(path.points.begin(), path.points.end(),
                            [](const Vec2& a, const Vec2& b) { return a.x() < b.x(); });
    if (mirrored) {
      EXPECT_GT(east->x(), 5.0);
    } else {
      EXPECT_LT(west->x(), 1.0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Planning, PlannerKinds,
                         ::testing::Values(PlannerKind::kAStar, PlannerKind::kRoadmap),
                         [](const auto& p) { return std::string(plannerKindName(p.param)); });

TEST(PreferredRadius, AWideWayRoundBeatsAGapTheControllerBalksAtButTheGapStaysOpen) {
  // 10 m × 20 m at 0.05 m, a wall across x = 5 with a 0.8 m slot on the straight line and
  // a 2 m opening 15 m to the north: the 0.35 m radius fits the slot, 0.45 m does not.
  auto rows = boxRows(200, 400);
  fill(rows, 98, 0, 102, 400);
  fill(rows, 98, 332, 102, 348, '.');  // the slot, y 2.6–3.4
  auto both = rows;
  fill(both, 98, 20, 102, 60, '.');  // the opening, y 17–19
  const Vec2 start(2.0, 3.0), goal(8.0, 3.0);

  PlannerConfig off;
  off.preferred_radius = 0.0;
  const Path through = makePathPlanner(textMap(both, 0.05), off)->plan(start, goal);
  ASSERT_TRUE(through.ok()) << through.reason;
  EXPECT_LT(through.min_clearance, 0.45) << "without a preference: through the slot";

  const Path round = makePathPlanner(textMap(both, 0.05), PlannerConfig{})->plan(start, goal);
  ASSERT_TRUE(round.ok()) << round.reason;
  EXPECT_GE(round.min_clearance, 0.44) << "preferred: round by the opening";
  EXPECT_GT(round.length, 25.0);

  const Path only = makePathPlanner(textMap(rows, 0.05), PlannerConfig{})->plan(start, goal);
  ASSERT_TRUE(only.ok()) << "the slot alone still leads there: " << only.reason;
  EXPECT_LT(only.min_clearance, 0.45);
}

// A start nearer a wall than the robot's radius moves to the nearest cell where the robot
// fits, and a cell whose clearance is the radius itself is one (0.25 m and 2.5 × 0.1 m are
// exact in the float clearance map). 4 m × 2 m at 0.1 m: the column 3 cells from the west
// wall has clearance (3 − 0.5) · 0.1 = 0.25 m.
TEST(SnappedStart, ACellWithClearanceEqualToTheRadiusFits) {
  const GridMap map = textMap(boxRows(40, 20), 0.1);
  PlannerConfig config;
  config.robot_radius = config.preferred_radius = 0.25;
  config.smooth = false;
  const auto planner = makePathPlanner(map, config);
  const Vec2 at_radius = map.pixelCentre({3, 10});
  ASSERT_EQ(planner->clearance(at_radius), 0.25);
  const Vec2 start = map.pixelCentre({2, 10});  // 0.15 m: too near
  const Path path = planner->plan(start, map.pixelCentre({30, 10}));
  ASSERT_TRUE(path.ok()) << path.reason;
  ASSERT_GE(path.points.size(), 2u);
  EXPECT_EQ(path.points[1], at_radius) << path.points[1].transpose();
}

TEST(PathFollower, CarrotRunsAheadAndProgressNeverGoesBack) {
  const std::vector<Vec2> path = {{0, 0}, {10, 0}, {10, 10}};
  PathFollower follower(path, {2.0, 1.5, 0.3, 1.0});
  auto s = follower.step({1.0, 0.2});
  EXPECT_NEAR(s.waypoint.x(), 3.0, 1e-9);
  EXPECT_NEAR(s.progress, 1.0, 1e-9);
  EXPECT_NEAR(s.remaining, 19.0, 1e-9);
  EXPECT_NEAR(s.off_path, 0.2, 1e-9);
  EXPECT_FALSE(s.final);
  s = follower.step({0.5, 0.0});  // pushed back: the carrot stays
  EXPECT_NEAR(s.progress, 1.0, 1e-9);
  s = follower.step({9.5, 3.0});  // beyond the corner, 0.5 m off the second leg
  EXPECT_NEAR(s.waypoint.y(), 5.0, 1e-9);
  EXPECT_FALSE(follower.offPath());
  s = follower.step({7.0, 3.0});
  EXPECT_TRUE(follower.offPath());  // 3 m from the path: the mission replans
  s = follower.step({10.0, 8.5});
  EXPECT_TRUE(s.final);
  EXPECT_EQ(s.waypoint, Vec2(10, 10));
  EXPECT_DOUBLE_EQ(s.tolerance, 0.3);
}

TEST(PathFollower, ACarrotWithinThePassToleranceMovesOn) {
  // A path that comes back near itself: the projection stays on the first leg while the
  // robot stands on the last, within the pass tolerance of the carrot; it must move on.
  const std::vector<Vec2> path = {{0, 0}, {4, 0}, {4, 0.6}, {0, 0.6}, {0, 5}};
  PathFollower follower(path, {2.0, 1.5, 0.3, 1.0});
  const Vec2 robot(3.6, 0.3);
  const auto s = follower.step(robot);
  EXPECT_GT((s.waypoint - robot).norm(), 1.0) << s.waypoint.transpose();
  // On by whole lookaheads: progress 3.6, the carrot at 5.6 m ((3.0, 0.6), 0.67 m from the
  // robot) moves on to 7.6 m along the path, (1.0, 0.6).
  EXPECT_NEAR((s.waypoint - Vec2(1.0, 0.6)).norm(), 0.0, 1e-9) << s.waypoint.transpose();
}

// A carrot exactly at the path's end is the final one: the goal's tolerance, not the pass
// tolerance (8 m + 2 m of lookahead on a 10 m path, exact in doubles).
TEST(PathFollower, ACarrotAtTheEndIsFinal) {
  PathFollower follower({{0, 0}, {10, 0}}, {2.0, 1.5, 0.3, 1.0});
  const auto s = follower.step({8.0, 0.0});
  EXPECT_TRUE(s.final);
  EXPECT_EQ(s.waypoint, Vec2(10, 0));
  EXPECT_DOUBLE_EQ(s.tolerance, 0.3);
  PathFollower short_of_it({{0, 0}, {10, 0}}, {2.0, 1.5, 0.3, 1.0});
  EXPECT_FALSE(short_of_it.step({7.5, 0.0}).final);
}

// The bounds, exact in doubles: a robot exactly off_path_limit from the path is still on
// it, and a carrot exactly the pass tolerance from the robot is far enough (it stays).
TEST(PathFollower, ExactlyAtTheLimitsIsStillOnThePathAndFarEnough) {
  PathFollower follower({{0, 0}, {10, 0}}, {2.0, 1.5, 0.3, 1.0});
  follower.step({3.0, 1.5});
  EXPECT_FALSE(follower.offPath());
  follower.step({3.0, 1.5 + 1e-9});
  EXPECT_TRUE(follower.offPath());
  // Lookahead 1 m: from (1, 0) the carrot at (2, 0) is exactly 1 m away.
  PathFollower near({{0, 0}, {2, 0}, {2, 5}}, {1.0, 1.5, 0.3, 1.0});
  EXPECT_EQ(near.step({1.0, 0.0}).waypoint, Vec2(2, 0));
  PathFollower nearer({{0, 0}, {2, 0}, {2, 5}}, {1.0, 1.5, 0.3, 1.0});
  EXPECT_NEAR((nearer.step({1.0 + 1e-9, 0.0}).waypoint - Vec2(2, 1)).norm(), 0.0, 1e-6)
      << "within it: moved on";
}

// Least clearance along a-b, sampled every 1 cm.
double lineClearance(const PathPlanner& planner, const Vec2& a, const Vec2& b) {
  double least = 1e9;
  for (int i = 0; i <= 1000; ++i)
    least = std::min(least, planner.clearance(a + (b - a) * (i / 1000.0)));
  return least;
}

TEST(PathFollower, TheCarrotIsPulledBackUntilTheLineToItClearsAPost) {
  // 10 m × 6 m at 0.05 m with one single-cell post (a speck of a SLAM map) at (5.0, 3.0);
  // the path bends 0.6 m round it. The controller heads straight for the carrot: 2.5 m on,
  // the line to it would graze the post.
  auto rows = boxRows(200, 120);
  fill(rows, 100, 60, 101, 61);
  const GridMap map = textMap(rows, 0.05);
  const auto planner = makePathPlanner(map, {});
  const std::vector<Vec2> path = {{2, 3}, {4.2, 3}, {5, 3.6}, {5.8, 3}, {8, 3}};
  const Vec2 robot(3.5, 3.0);
  PathFollower blind(path, {2.5, 1.5, 0.3, 1.0});
  const auto straight = blind.step(robot);
  EXPECT_LT(lineClearance(*planner, robot, straight.waypoint), 0.2);
  EXPECT_FALSE(straight.sighted);

  PathFollower follower(path, {2.5, 1.5, 0.3, 1.0},
                        [&](const Vec2& p) { return planner->clearance(p); });
  const auto s = follower.step(robot);
  EXPECT_TRUE(s.sighted);
  EXPECT_GE(lineClearance(*planner, robot, s.waypoint), 0.45) << s.waypoint.transpose();
  EXPECT_GE((s.waypoint - robot).norm(), 0.5);  // not so near that control calls it reached
  EXPECT_DOUBLE_EQ(s.tolerance, 0.2);
  // Past the post the line is clear again: the full lookahead, the pass tolerance.
  const auto later = follower.step({5.0, 3.6});
  EXPECT_FALSE(later.sighted);
  EXPECT_DOUBLE_EQ(later.tolerance, 1.0);
}

// The line to the carrot is sampled up to 1000 m (longer than any map); a longer one (only
// an absurd pose makes one) has no known clearance, and the carrot is pulled back.
TEST(PathFollower, ALineUpToAThousandMetresIsSampled) {
  const std::vector<Vec2> path = {{0, 0}, {2000, 0}};
  const auto open = [](const Vec2&) { return 5.0; };
  PathFollower at_bound(path, {1000.0, 1.5, 0.3, 1.0}, open);
  EXPECT_FALSE(at_bound.step({0, 0}).sighted);
  PathFollower beyond(path, {1000.5, 1.5, 0.3, 1.0}, open);
  const auto s = beyond.step({0, 0});
  EXPECT_TRUE(s.sighted);
  EXPECT_LE(s.waypoint.x(), 1000.0 + 1e-9);
}

TEST(PathProjection, DistanceProgressRemaining) {
  const std::vector<Vec2> path = {{0, 0}, {4, 0}, {4, 3}};
  const auto p = projectOntoPath(path, {5.0, 1.0});
  EXPECT_EQ(p.segment, 1u);
  EXPECT_NEAR(p.distance, 1.0, 1e-12);
  EXPECT_NEAR(p.progress, 5.0, 1e-12);
  EXPECT_NEAR(p.remaining, 2.0, 1e-12);
  EXPECT_NEAR(lookaheadPoint(path, {2.0, -1.0}, 3.0).y(), 1.0, 1e-12);
  EXPECT_EQ(lookaheadPoint(path, {2.0, -1.0}, 30.0), Vec2(4, 3));
}

// A path may hold a vertex twice (a leg of length 0, as a plan that starts on its first
// waypoint does): the lookahead point at the start of such a leg is its vertex, not 0/0.
TEST(PathProjection, ALegOfLengthZeroGivesItsVertex) {
  const std::vector<Vec2> path = {{1, 1}, {1, 1}, {3, 1}};
  EXPECT_EQ(lookaheadPoint(path, {1.0, 1.0}, 0.0), Vec2(1, 1));
  EXPECT_EQ(lookaheadPoint(path, {1.0, 0.5}, 1.5), Vec2(2.5, 1));
}

// A point as near to a later leg of the path as to an earlier one projects onto the
// earlier: the follower must not skip ahead along a U-shaped path.
TEST(PathProjection, ATieGoesToTheEarlierPartOfThePath) {
  const std::vector<Vec2> path = {{0, 0}, {4, 0}, {4, 2}, {0, 2}};
  const auto p = projectOntoPath(path, {1.0, 1.0});  // 1 m from the first and the last leg
  EXPECT_EQ(p.segment, 0u);
  EXPECT_NEAR(p.progress, 1.0, 1e-12);
  EXPECT_NEAR(p.remaining, 9.0, 1e-12);
  EXPECT_NEAR((lookaheadPoint(path, {1.0, 1.0}, 1.0) - Vec2(2.0, 0.0)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace marblebot::planning
