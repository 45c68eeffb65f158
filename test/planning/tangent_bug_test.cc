// Tangent bug around a convex and a concave obstacle, on synthetic scans ray-cast from a
// small map by the simulator's own ray casting (sim/ray_casting.h), with the reference
// lidar's geometry. The robot is a point that moves 0.15 m per scan straight at the
// waypoint: the planner alone, without the controller's avoidance to hide its mistakes.
#include "planning/tangent_bug.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/lidar.h"
#include "sim/ray_casting.h"
#include "test/planning/small_maps.h"

namespace marblebot::planning {
namespace {

using testing::boxRows;
using testing::fill;
using testing::textMap;

LaserScan castScan(const GridMap& map, const Pose2D& pose, std::int64_t tick) {
  const sim::LidarConfig lidar;  // 200 beams over ±2.27 rad, 10 m, 0.2 m ahead
  std::vector<float> ranges(lidar.beams);
  const Vec2 origin = toParent(pose, {lidar.mount_x, 0.0});
  for (int i = 0; i < lidar.beams; ++i) {
    const double a = pose.theta + lidar.angle_min + i * lidar.angleIncrement();
    const auto hit = sim::castGridRay(map, origin, {std::cos(a), std::sin(a)}, lidar.range_max);
    ranges[i] = static_cast<float>(hit.distance);
  }
  LaserScan scan = sim::makeLaserScan(lidar, std::move(ranges));
  scan.tick = tick;
  scan.utime = tick * 100000;
  return scan;
}

struct Outcome {
  bool reached = false;
  double travelled = 0.0;
  double closest = 1e9;  // m, to the nearest wall cell centre less half a cell
  std::vector<Vec2> trail;
};

double wallDistance(const GridMap& map, const Vec2& p) {
  double best = 1e9;
  for (int r = 0; r < map.height(); ++r) {
    for (int c = 0; c < map.width(); ++c) {
      if (map.at(Pixel{c, r}) != Cell::kOccupied) continue;
      const Vec2 q = map.pixelCentre({c, r});
      const double h = 0.5 * map.resolution();
      best = std::min(best, std::hypot(std::max(0.0, std::abs(p.x() - q.x()) - h),
                                       std::max(0.0, std::abs(p.y() - q.y()) - h)));
    }
  }
  return best;
}

Outcome drive(const GridMap& map, Pose2D pose, const Vec2& goal, BugVariant variant,
              int max_steps = 1500) {
  TangentBugConfig config;
  config.variant = variant;
  TangentBug bug(config, goal);
  Outcome out;
  for (int k = 0; k < max_steps; ++k) {
    const BugStep step = bug.step(castScan(map, pose, k), pose);
    if (step.mode == BugMode::kArrived) {
      out.reached = true;
      break;
    }
    if (step.mode == BugMode::kUnreachable) break;
    const Vec2 d = step.waypoint - pose.position();
    if (d.norm() < 1e-9) continue;
    const double move = std::min(0.15, d.norm());
    const Vec2 next = pose.position() + d.normalized() * move;
    out.travelled += move;
    pose = {next.x(), next.y(), std::atan2(d.y(), d.x())};
    if (k % 4 == 0) out.closest = std::min(out.closest, wallDistance(map, next));
    out.trail.push_back(next);
  }
  return out;
}

// A post 2 m ahead across the line to the goal, open ground at 2 m + `step` round it: its
// edges are endpoints when the range step is at least `jump` (1 m) and not below it.
BugStep stepPastAPost(float step) {
  const sim::LidarConfig lidar;
  std::vector<float> ranges(lidar.beams, 2.0f + step);
  for (int i = 0; i < lidar.beams; ++i) {
    if (std::abs(lidar.angle_min + i * lidar.angleIncrement()) <= 0.3) ranges[i] = 2.0f;
  }
  TangentBug bug(TangentBugConfig{}, {20.0, 0.0});
  return bug.step(sim::makeLaserScan(lidar, std::move(ranges)), Pose2D{});
}

TEST(TangentBug, ARangeStepOfTheJumpIsAnEdgeAndASmallerOneIsNot) {
  const Vec2 at_jump = stepPastAPost(1.0f).waypoint;  // 2 m and 3 m: a step of exactly 1 m
  EXPECT_GT(std::abs(std::atan2(at_jump.y(), at_jump.x())), 0.3) << at_jump.transpose();
  const Vec2 below = stepPastAPost(0.99f).waypoint;  // no edge: straight for the goal
  EXPECT_LT(std::abs(std::atan2(below.y(), below.x())), 1e-9) << below.transpose();
}

// Within the goal tolerance the bug has arrived: its step is the goal itself, final, at the
// goal tolerance, and it stays arrived.
TEST(TangentBug, AtTheGoalItsStepIsTheFinalGoal) {
  const sim::LidarConfig lidar;
  const TangentBugConfig config;
  const Vec2 goal(0.5 * config.goal_tolerance, 0.0);
  TangentBug bug(config, goal);
  for (int k = 0; k < 2; ++k) {
    const BugStep step =
        bug.step(sim::makeLaserScan(lidar, std::vector<float>(lidar.beams, 5.0f)), Pose2D{});
    EXPECT_EQ(step.mode, BugMode::kArrived);
    EXPECT_TRUE(step.final);
    EXPECT_EQ(step.waypoint, goal);
    EXPECT_EQ(step.tolerance, config.goal_tolerance);
  }
}

// 24 m × 14 m (0.2 m cells) with a 2 m × 6 m block across the straight line.
GridMap convexMap() {
  auto rows = boxRows(120, 70);
  fill(rows, 55, 20, 65, 50);
  return textMap(rows, 0.2);
}

// The same room with a U whose mouth faces the start: the goal lies behind its back
// wall, so heading straight for it leads into the cup (a local minimum).
GridMap concaveMap() {
  auto rows = boxRows(120, 70);
  fill(rows, 60, 15, 64, 55);  // back wall, 8 m
  fill(rows, 40, 15, 64, 19);  // north arm, 4.8 m long
  fill(rows, 40, 51, 64, 55);  // south arm
  return textMap(rows, 0.2);
}

TEST(TangentBug, AroundAConvexObstacle) {
  const GridMap map = convexMap();
  for (BugVariant v : {BugVariant::kClassic, BugVariant::kGreedy}) {
    const Outcome o = drive(map, {3.0, 7.0, 0.0}, {21.0, 7.0}, v);
    EXPECT_TRUE(o.reached) << bugVariantName(v);
    // The shortest way round is about 18.5 m; measured 27.2 m (classic): the point robot
    // heads for an edge, then swings round the block's far corner.
    EXPECT_LT(o.travelled, 1.6 * 18.5) << bugVariantName(v);
    // No wall contact. (The edge offset is 0.7 m, but a point robot cuts the corner once
    // the goal is in view; on the robot the controller keeps its own distance.)
    EXPECT_GT(o.closest, 0.1) << bugVariantName(v);
  }
}

TEST(TangentBug, OutOfAConcaveObstacle) {
  const GridMap map = concaveMap();
  const Outcome o = drive(map, {3.0, 7.0, 0.0}, {21.0, 7.0}, BugVariant::kClassic);
  // Straight at the goal leads into the cup; only boundary following gets it out (the
  // greedy variant alone circles at its mouth).
  EXPECT_TRUE(o.reached);
  EXPECT_GT(o.closest, 0.1);
  EXPECT_LT(o.travelled, 100.0);  // measured 76 m; the shortest way is about 21 m
}

TEST(TangentBug, UnreachableGoalEndsInALoopNotForever) {
  auto rows = boxRows(120, 70);
  fill(rows, 70, 20, 100, 50);      // a closed box ...
  fill(rows, 72, 22, 98, 48, '.');  // ... hollow inside
  const GridMap map = textMap(rows, 0.2);
  TangentBugConfig config;
  TangentBug bug(config, {17.0, 7.0});  // inside the box
  Pose2D pose{3.0, 7.0, 0.0};
  BugMode last = BugMode::kMotionToGoal;
  for (int k = 0; k < 3000 && last != BugMode::kUnreachable; ++k) {
    const BugStep step = bug.step(castScan(map, pose, k), pose);
    last = step.mode;
    const Vec2 d = step.waypoint - pose.position();
    if (d.norm() < 1e-9) continue;
    const Vec2 next = pose.position() + d.normalized() * std::min(0.15, d.norm());
    pose = {next.x(), next.y(), std::atan2(d.y(), d.x())};
  }
  EXPECT_EQ(last, BugMode::kUnreachable);
}

}  // namespace
}  // namespace marblebot::planning
