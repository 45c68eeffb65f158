// The shipped engine (control/obstacle_goal.fll) driven with known situations: values in,
// the command out, through real FuzzyLite.
#include "control/controller.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "control/control_config.h"
#include "test/control/engine_file.h"
#include "test/support/synthetic_scan.h"

namespace marblebot::control {
namespace {

using marblebot::testing::makeScan;
using marblebot::testing::SyntheticWorld;

ControllerConfig shippedConfig() {
  ControllerConfig c;
  c.engine_path = testing::engineFile("obstacle_goal.fll");
  return c;
}

Goal waypoint(double x, double y) {
  Goal g;
  g.kind = GoalKind::kWaypoint;
  g.position = Vec2(x, y);
  return g;
}

// The robot at the origin heading +x; a goal at (x, y) in that frame.
ControlStep stepAt(FuzzyController& c, const SyntheticWorld& world, const Goal& goal) {
  return c.step(makeScan(world), Pose2D{}, goal);
}

TEST(FuzzyController, FreePathDrivesStraightAtTheGoalAtFullSpeed) {
  FuzzyController c(shippedConfig());
  const ControlStep s = stepAt(c, SyntheticWorld{}, waypoint(6.0, 0.0));
  EXPECT_NEAR(s.drive.linear, 1.2, 1e-9);
  EXPECT_NEAR(s.drive.angular, 0.0, 1e-9);
}

TEST(FuzzyController, FreePathTurnsTowardsTheGoalSide) {
  FuzzyController c(shippedConfig());
  const ControlStep left = stepAt(c, SyntheticWorld{}, waypoint(4.0, 2.0));  // ~27° left
  const ControlStep right = stepAt(c, SyntheticWorld{}, waypoint(4.0, -2.0));
  EXPECT_GT(left.drive.angular, 0.3);
  EXPECT_LT(right.drive.angular, -0.3);
  EXPECT_NEAR(left.drive.angular, -right.drive.angular, 1e-9);
  EXPECT_GT(left.drive.linear, 0.2);  // still moving while it turns a little
}

TEST(FuzzyController, GoalBehindTurnsInPlace) {
  FuzzyController c(shippedConfig());
  for (const double y : {0.3, -0.3}) {
    const ControlStep s = stepAt(c, SyntheticWorld{}, waypoint(-5.0, y));
    EXPECT_EQ(s.drive.linear, 0.0) << "y=" << y;
    EXPECT_GT(std::abs(s.drive.angular), 1.0) << "y=" << y;
    EXPECT_EQ(s.drive.angular > 0.0, y > 0.0) << "turns the short way round";
  }
}

TEST(FuzzyController, WallDeadAheadSlowsDownAndTurnsAway) {
  FuzzyController c(shippedConfig());
  for (const double ahead : {0.7, 0.5}) {  // wall distance from the robot centre
    SyntheticWorld world;
    world.walls.push_back({{ahead, -3.0}, {ahead, 3.0}});
    const ControlStep s = stepAt(c, world, waypoint(5.0, 0.0));
    EXPECT_LE(s.drive.linear, ahead > 0.6 ? 0.35 : 0.05) << ahead;  // free path: 1.2
    EXPECT_GE(std::abs(s.drive.angular), ahead > 0.6 ? 0.5 : 0.7) << ahead;
  }
}

TEST(FuzzyController, APostAgainstTheBumperBacksTheRobotOff) {
  // A single-pixel post of a SLAM map 3 cm ahead of the bumper (0.22 m from the centre):
  // turning in place would sweep the chassis corners (0.26 m) into it, so without backing
  // off the robot stays jammed there (cluttered seed 2: 130 s). A little farther it only
  // stops and turns, never backs.
  FuzzyController c(shippedConfig());
  for (const double y : {0.05, -0.05}) {
    SyntheticWorld world;
    world.discs.push_back({{0.275, y}, 0.025});
    const ControlStep s = stepAt(c, world, waypoint(5.0, 0.0));
    EXPECT_LT(s.drive.linear, -0.05) << "y=" << y;
  }
  SyntheticWorld near;
  near.discs.push_back({{0.475, 0.05}, 0.025});
  EXPECT_GE(stepAt(c, near, waypoint(5.0, 0.0)).drive.linear, 0.0);
}

TEST(FuzzyController, BlockedAheadWithTheWayToTheGoalOpenTurnsToTheGoal) {
  // Cluttered seed 102 at 300 s: a post 0.45 m ahead, another 0.43 m back-left, the
  // waypoint (kept in sight by the planner) 0.8 m away 42° to the left. The avoidance
  // rules for the two posts balanced out and the robot stood for 1,000 s turning at
  // under 0.2 rad/s; it must turn to the goal's side, in place (nothing within 0.3 m).
  FuzzyController c(shippedConfig());
  SyntheticWorld world;
  world.discs.push_back({{0.5 * std::cos(-0.15), 0.5 * std::sin(-0.15)}, 0.05});
  world.discs.push_back({{0.48 * std::cos(1.9), 0.48 * std::sin(1.9)}, 0.05});
  const ControlStep s = stepAt(c, world, waypoint(0.8 * std::cos(0.73), 0.8 * std::sin(0.73)));
  EXPECT_GT(s.drive.angular, 0.8);
  EXPECT_LE(s.drive.linear, 0.05);
}

TEST(FuzzyController, ObstacleAheadLeftTurnsRightAndViceVersa) {
  FuzzyController c(shippedConfig());
  SyntheticWorld left_box;
  left_box.discs.push_back({{0.8, 0.25}, 0.2});
  SyntheticWorld right_box;
  right_box.discs.push_back({{0.8, -0.25}, 0.2});
  const ControlStep l = stepAt(c, left_box, waypoint(5.0, 0.0));
  const ControlStep r = stepAt(c, right_box, waypoint(5.0, 0.0));
  EXPECT_LT(l.drive.angular, -0.5);
  EXPECT_GT(r.drive.angular, 0.5);
  EXPECT_LT(l.drive.linear, 0.6);  // slower than on a free path (1.2)
}

TEST(FuzzyController, ObstacleAheadTurnsToTheOpenSide) {
  FuzzyController c(shippedConfig());
  SyntheticWorld world;
  world.walls.push_back({{0.7, -3.0}, {0.7, 3.0}});    // wall ahead
  world.walls.push_back({{-1.0, -0.6}, {0.7, -0.6}});  // and a wall close on the right
  const ControlStep s = stepAt(c, world, waypoint(5.0, -0.2));
  EXPECT_GT(s.drive.angular, 0.5) << "left is open, right is closed";
}

TEST(FuzzyController, MarbleGoalDrivesIntoItsShortBeams) {
  FuzzyController c(shippedConfig());
  SyntheticWorld world;
  world.discs.push_back({{0.95, 0.0}, 0.5});  // marble surface 0.45 m from the centre
  Goal marble = waypoint(0.95, 0.0);
  marble.kind = GoalKind::kMarble;
  const ControlStep m = stepAt(c, world, marble);
  EXPECT_GT(m.scan.beams_excluded, 10);
  EXPECT_EQ(m.scan.front, c.config().scan.max_range) << "the marble is not an obstacle";
  EXPECT_FALSE(m.arrived);
  EXPECT_GE(m.drive.linear, 0.3);
  EXPECT_NEAR(m.drive.angular, 0.0, 0.05);

  // The same circle as an ordinary obstacle in front of a waypoint: the robot stops.
  SyntheticWorld blocked = world;
  const ControlStep w = stepAt(c, blocked, waypoint(3.0, 0.0));
  EXPECT_LT(w.drive.linear, 0.05);
}

TEST(FuzzyController, MarbleGoalStillKeepsClearOfWalls) {
  FuzzyController c(shippedConfig());
  SyntheticWorld world;
  world.discs.push_back({{2.0, 0.6}, 0.5});
  world.walls.push_back({{-1.0, 0.35}, {1.0, 0.35}});  // wall 0.35 m on the left
  Goal marble = waypoint(2.0, 0.6);
  marble.kind = GoalKind::kMarble;
  const ControlStep s = stepAt(c, world, marble);
  EXPECT_NEAR(s.scan.obstacle_distance, 0.35, 0.02) << "the wall still counts";
  EXPECT_LT(s.drive.angular, 0.0) << "steers away from the wall, not into it";
}

TEST(FuzzyController, ArrivedWaypointStops) {
  FuzzyController c(shippedConfig());
  Goal g = waypoint(0.2, 0.05);
  g.tolerance = 0.3;
  const ControlStep s = stepAt(c, SyntheticWorld{}, g);
  EXPECT_TRUE(s.arrived);
  EXPECT_EQ(s.drive.linear, 0.0);
  EXPECT_EQ(s.drive.angular, 0.0);
}

// A goal's own tolerance decides arrival; a goal that gives none (0) gets the configured
// default, and a distance equal to the tolerance is arrival.
TEST(FuzzyController, AGoalOfNoToleranceTakesTheDefault) {
  ControllerConfig config = shippedConfig();
  config.default_tolerance = 0.25;
  FuzzyController c(config);
  Goal g = waypoint(0.2, 0.0);
  g.tolerance = 0.0;
  EXPECT_TRUE(stepAt(c, SyntheticWorld{}, g).arrived) << "0.2 m, within the default 0.25 m";
  g.tolerance = 0.1;
  EXPECT_FALSE(stepAt(c, SyntheticWorld{}, g).arrived) << "0.2 m, beyond its own 0.1 m";
  g.tolerance = 0.2;
  EXPECT_TRUE(stepAt(c, SyntheticWorld{}, g).arrived) << "on its tolerance";
  g = waypoint(0.3, 0.0);
  g.tolerance = 0.0;
  EXPECT_FALSE(stepAt(c, SyntheticWorld{}, g).arrived) << "0.3 m, beyond the default";
}

// The limits come from the config file and bind the engine: where the shipped engine
// asks for more than the configured limit (full speed 1.2 m/s on a free path, a fast
// turn in place for a goal behind), the command is exactly the limit, with the sign the
// engine chose; where it asks for less, its answer passes unchanged.
TEST(FuzzyController, EngineOutputBeyondTheConfiguredLimitsIsClampedToThem) {
  const std::string yaml = (std::filesystem::temp_directory_path() /
                            (std::to_string(::getpid()) + "_controller_limits.yaml"))
                               .string();
  std::ofstream(yaml) << "engine: " << testing::engineFile("obstacle_goal.fll")
                      << "\nlimits: {max_linear: 0.5, max_angular: 0.8}\n";
  const ControllerConfig config = loadControlConfig(yaml).controller;
  std::filesystem::remove(yaml);
  ASSERT_EQ(config.limits.max_linear, 0.5);
  ASSERT_EQ(config.limits.max_angular, 0.8);
  FuzzyController limited(config);
  ControllerConfig loose = shippedConfig();
  loose.limits = DriveLimits{5.0, 9.0};  // above anything the engine asks for
  FuzzyController raw(loose);

  const ControlStep free_raw = stepAt(raw, SyntheticWorld{}, waypoint(6.0, 0.0));
  const ControlStep free_limited = stepAt(limited, SyntheticWorld{}, waypoint(6.0, 0.0));
  ASSERT_GT(free_raw.drive.linear, 0.5) << "the engine asks for more than the limit";
  EXPECT_EQ(free_limited.drive.linear, 0.5);
  EXPECT_EQ(free_limited.drive.angular, free_raw.drive.angular) << "within its limit";

  for (const double y : {0.3, -0.3}) {
    const ControlStep behind_raw = stepAt(raw, SyntheticWorld{}, waypoint(-5.0, y));
    const ControlStep behind_limited = stepAt(limited, SyntheticWorld{}, waypoint(-5.0, y));
    ASSERT_GT(std::abs(behind_raw.drive.angular), 0.8) << "y=" << y;
    EXPECT_EQ(behind_limited.drive.angular, y > 0.0 ? 0.8 : -0.8) << "y=" << y;
    EXPECT_EQ(behind_limited.drive.linear, behind_raw.drive.linear) << "y=" << y;
  }

  // A slow turn towards a goal a little to the left: below both limits, unchanged.
  const ControlStep gentle_raw = stepAt(raw, SyntheticWorld{}, waypoint(4.0, 2.0));
  const ControlStep gentle_limited = stepAt(limited, SyntheticWorld{}, waypoint(4.0, 2.0));
  ASSERT_LT(gentle_raw.drive.linear, 0.5);
  ASSERT_LT(std::abs(gentle_raw.drive.angular), 0.8);
  EXPECT_EQ(gentle_limited.drive.linear, gentle_raw.drive.linear);
  EXPECT_EQ(gentle_limited.drive.angular, gentle_raw.drive.angular);
}

// Over a sweep of every input the engine's output is finite and within the limits, and
// somewhere reaches them (the sweep is not all slow commands).
TEST(FuzzyController, SweepStaysFiniteAndReachesTheLimits) {
  ControllerConfig config = shippedConfig();
  config.limits = DriveLimits{0.5, 0.8};
  FuzzyController c(config);
  double max_v = 0.0;
  double max_w = 0.0;
  for (double od : {0.1, 0.4, 0.7, 1.2, 3.0, 6.0})
    for (double ob = -2.5; ob <= 2.5; ob += 0.5)
      for (double fr : {0.2, 0.6, 1.5, 5.0})
        for (double ls : {0.3, 1.5, 4.0})
          for (double rs : {0.3, 1.5, 4.0})
            for (double gd : {0.0, 0.5, 2.0, 12.0})
              for (double gb = -3.2; gb <= 3.2; gb += 0.4)
                for (bool marble : {false, true}) {
                  ScanFeatures sf{od, ob, fr, ls, rs, 0, 0};
                  GoalFeatures gf;
                  gf.distance = gd;
                  gf.bearing = gb;
                  gf.marble = marble;
                  const DriveCommand d = c.evaluate(sf, gf);
                  ASSERT_TRUE(std::isfinite(d.linear) && std::isfinite(d.angular));
                  max_v = std::max(max_v, std::abs(d.linear));
                  max_w = std::max(max_w, std::abs(d.angular));
                }
  EXPECT_EQ(max_v, 0.5);
  EXPECT_EQ(max_w, 0.8);
}

}  // namespace
}  // namespace marblebot::control
