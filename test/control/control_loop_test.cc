// The timing rules on simulation time: one answer per scan, tagged; stop without a goal,
// with a stale goal, without a pose; the deadman when scans stop.
#include "control/control_loop.h"

#include <gtest/gtest.h>

#include <limits>
#include <numbers>

#include "test/control/engine_file.h"
#include "test/support/synthetic_scan.h"

namespace marblebot::control {
namespace {

constexpr std::int64_t kTick = 100'000;  // 0.1 s

struct LoopFixture : ::testing::Test {
  LoopFixture() : controller(config()), loop(controller, LoopConfig{}) {}
  static ControllerConfig config() {
    ControllerConfig c;
    c.engine_path = testing::engineFile("obstacle_goal.fll");
    return c;
  }
  Scan scanAt(std::int64_t k) const {
    return marblebot::testing::makeScan({}, {}, 0.0, 1, 200, k * kTick, k);
  }
  TimedPose poseAt(std::int64_t utime) const { return {utime, Pose2D{}, 0.0, 0.0}; }
  Goal goalAt(std::int64_t utime, GoalKind kind = GoalKind::kWaypoint) const {
    Goal g;
    g.utime = utime;
    g.kind = kind;
    g.position = Vec2(5.0, 0.0);
    return g;
  }

  FuzzyController controller;
  ControlLoop loop;
};

TEST_F(LoopFixture, EveryScanIsAnsweredWithItsTickAndUtime) {
  loop.onPose(poseAt(3 * kTick));
  loop.onGoal(goalAt(3 * kTick));
  const DriveOutput out = loop.onScan(scanAt(3));
  EXPECT_EQ(out.tick, 3);
  EXPECT_EQ(out.utime, 3 * kTick);
  EXPECT_EQ(out.mode, Mode::kDriving);
  EXPECT_GT(out.drive.linear, 1.0);
}

TEST_F(LoopFixture, NoGoalOrKindNoneStops) {
  loop.onPose(poseAt(0));
  DriveOutput out = loop.onScan(scanAt(0));
  EXPECT_EQ(out.mode, Mode::kNoGoal);
  EXPECT_EQ(out.drive.linear, 0.0);
  EXPECT_EQ(out.tick, 0);
  loop.onGoal(goalAt(kTick, GoalKind::kNone));
  out = loop.onScan(scanAt(1));
  EXPECT_EQ(out.mode, Mode::kNoGoal);
  EXPECT_EQ(out.drive.angular, 0.0);
}

TEST_F(LoopFixture, StaleGoalStopsAndAFreshOneDrivesAgain) {
  loop.onGoal(goalAt(0));
  for (std::int64_t k = 0; k <= 15; ++k) {
    loop.onPose(poseAt(k * kTick));
    const DriveOutput out = loop.onScan(scanAt(k));
    if (k <= 10) {
      EXPECT_EQ(out.mode, Mode::kDriving) << k;  // 1.0 s old is still fresh
    } else {
      EXPECT_EQ(out.mode, Mode::kStaleGoal) << k;
      EXPECT_EQ(out.drive.linear, 0.0);
    }
  }
  loop.onGoal(goalAt(15 * kTick));
  EXPECT_EQ(loop.onScan(scanAt(15)).mode, Mode::kDriving);
}

// utimes come from messages: the extremes (found by fuzz_control_messages) read as a goal
// from very long ago, a pose from far ahead, without overflowing the differences.
TEST_F(LoopFixture, ExtremeUtimesAreStaleNotOverflowing) {
  constexpr std::int64_t kMin = std::numeric_limits<std::int64_t>::min();
  constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
  loop.onGoal(goalAt(kMin));
  loop.onPose(poseAt(kMax));
  EXPECT_EQ(loop.onScan(scanAt(0)).mode, Mode::kStaleGoal);
  loop.onGoal(goalAt(0));
  EXPECT_NE(loop.onScan(scanAt(0)).mode, Mode::kDriving);  // the pose is from far ahead
  (void)loop.onPose(poseAt(kMin));  // the deadman's differences too (UBSan, build-asan)
}

TEST_F(LoopFixture, NoPoseStops) {
  loop.onGoal(goalAt(0));
  EXPECT_EQ(loop.onScan(scanAt(0)).mode, Mode::kNoPose);
  loop.onPose(poseAt(0));
  EXPECT_EQ(loop.onScan(scanAt(1)).mode, Mode::kDriving) << "0.1 s old pose is bridged";
  EXPECT_EQ(loop.onScan(scanAt(5)).mode, Mode::kDriving) << "0.5 s old (pose_max_age) too";
  EXPECT_EQ(loop.onScan(scanAt(6)).mode, Mode::kNoPose) << "0.6 s old pose is not";
}

// A pose ahead of the scan is used as far ahead as the oldest one allowed is behind it.
TEST_F(LoopFixture, APoseAheadOfTheScanIsUsedUpToTheMaximumAge) {
  loop.onGoal(goalAt(0));
  loop.onPose(poseAt(5 * kTick));
  EXPECT_EQ(loop.onScan(scanAt(0)).mode, Mode::kDriving) << "0.5 s ahead";
  ControlLoop other(controller, LoopConfig{});
  other.onGoal(goalAt(0));
  other.onPose(poseAt(6 * kTick));
  EXPECT_EQ(other.onScan(scanAt(0)).mode, Mode::kNoPose) << "0.6 s ahead";
}

TEST_F(LoopFixture, OldPoseIsAdvancedAlongItsVelocities) {
  loop.onGoal(goalAt(0));
  TimedPose p = poseAt(0);
  p.v = 1.0;
  p.omega = 0.0;
  loop.onPose(p);
  const DriveOutput out = loop.onScan(scanAt(2));  // 0.2 s later: the robot is at x = 0.2
  ASSERT_TRUE(out.step);
  EXPECT_NEAR(out.step->goal.distance, 4.8, 1e-9);
}

TEST_F(LoopFixture, DeadmanStopsWhenScansStopAndRepeatsAtTheTickRate) {
  loop.onGoal(goalAt(0));
  loop.onPose(poseAt(0));
  loop.onScan(scanAt(0));
  int stops = 0;
  for (std::int64_t utime = 4'000; utime <= 1'000'000; utime += 4'000) {  // 250 Hz poses
    if (auto out = loop.onPose(poseAt(utime))) {
      ++stops;
      EXPECT_GT(utime, 500'000) << "not before 0.5 s without a scan";
      EXPECT_EQ(out->mode, Mode::kScanTimeout);
      EXPECT_EQ(out->tick, 0) << "tagged with the last scan's tick";
      EXPECT_EQ(out->drive.linear, 0.0);
      EXPECT_EQ(out->drive.angular, 0.0);
    }
  }
  EXPECT_EQ(stops, 5) << "0.5..1.0 s: one stop per 0.1 s";
  loop.onScan(scanAt(10));
  EXPECT_FALSE(loop.onPose(poseAt(1'004'000)).has_value()) << "scans are back";
}

// The prediction moves along the pose's heading and turns at its yaw rate: heading +y at
// 1 m/s for 0.2 s is 0.2 m north; turning at 1 rad/s the midpoint heading bends it left.
// Seen through the goal (5, 0): its distance from the predicted pose.
TEST_F(LoopFixture, PosePredictionFollowsTheHeadingAndTurn) {
  loop.onGoal(goalAt(0));
  loop.onPose({0, Pose2D{1.0, 2.0, std::numbers::pi / 2}, 1.0, 0.0});
  const DriveOutput north = loop.onScan(scanAt(2));
  ASSERT_TRUE(north.step);
  EXPECT_NEAR(north.step->goal.distance, std::hypot(5.0 - 1.0, 2.2), 1e-9);

  loop.onPose({0, Pose2D{0.0, 0.0, 0.0}, 1.0, 1.0});
  const DriveOutput turning = loop.onScan(scanAt(2));
  ASSERT_TRUE(turning.step);
  const Vec2 p(0.2 * std::cos(0.1), 0.2 * std::sin(0.1));
  EXPECT_NEAR(turning.step->goal.distance, (Vec2(5.0, 0.0) - p).norm(), 1e-9);
  EXPECT_NEAR(turning.step->goal.bearing, wrapAngle(std::atan2(-p.y(), 5.0 - p.x()) - 0.2), 1e-9);
}

TEST(ControlLoopLockstep, ScanKWaitsForGoalK) {
  LoopConfig config;
  config.wait_for_goal = true;
  FuzzyController controller(LoopFixture::config());
  ControlLoop loop(controller, config);
  loop.onPose({3 * kTick, Pose2D{}, 0.0, 0.0});
  Goal goal;
  goal.kind = GoalKind::kWaypoint;
  goal.position = Vec2(5.0, 0.0);
  goal.utime = 2 * kTick;
  EXPECT_FALSE(loop.offerGoal(goal, 2).has_value()) << "no scan held";
  const Scan scan = marblebot::testing::makeScan({}, {}, 0.0, 1, 200, 3 * kTick, 3);
  EXPECT_FALSE(loop.offerScan(scan).has_value()) << "GOAL 3 is not in yet";
  goal.utime = 3 * kTick;
  const auto out = loop.offerGoal(goal, 3);
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out->tick, 3);
  EXPECT_EQ(out->mode, Mode::kDriving) << "answered with GOAL 3";
  // A goal that comes first lets its scan through at once.
  goal.utime = 4 * kTick;
  EXPECT_FALSE(loop.offerGoal(goal, 4).has_value());
  EXPECT_TRUE(
      loop.offerScan(marblebot::testing::makeScan({}, {}, 0.0, 1, 200, 4 * kTick, 4)).has_value());
}

TEST_F(LoopFixture, WithoutWaitingEveryScanIsAnsweredAtOnce) {
  EXPECT_TRUE(loop.offerScan(scanAt(1)).has_value());
  EXPECT_FALSE(loop.offerGoal(goalAt(kTick), 1).has_value());
}

}  // namespace
}  // namespace marblebot::control
