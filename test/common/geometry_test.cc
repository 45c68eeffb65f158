#include "common/geometry.h"

#include <gtest/gtest.h>

namespace marblebot {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(WrapAngle, MapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrapAngle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrapAngle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrapAngle(-kPi), kPi);
  EXPECT_NEAR(wrapAngle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(2 * kPi + 0.25), 0.25, 1e-12);
  EXPECT_NEAR(wrapAngle(-2 * kPi - 0.25), -0.25, 1e-12);
  EXPECT_NEAR(wrapAngle(1e6), std::remainder(1e6, 2 * kPi), 1e-9);
}

TEST(AngleDiff, TakesTheShortWayRound) {
  EXPECT_NEAR(angleDiff(kPi - 0.1, -kPi + 0.1), 0.2, 1e-12);
  EXPECT_NEAR(angleDiff(-kPi + 0.1, kPi - 0.1), -0.2, 1e-12);
}

TEST(Pose2D, ComposeWithInverseIsIdentity) {
  const Pose2D p{1.5, -2.0, 2.5};
  const Pose2D id = compose(p, inverse(p));
  EXPECT_NEAR(id.x, 0.0, 1e-12);
  EXPECT_NEAR(id.y, 0.0, 1e-12);
  EXPECT_NEAR(id.theta, 0.0, 1e-12);
}

TEST(Pose2D, ComposeMovesAlongTheHeading) {
  const Pose2D robot{1.0, 1.0, kPi / 2};
  const Pose2D ahead = compose(robot, Pose2D{2.0, 0.0, 0.0});
  EXPECT_NEAR(ahead.x, 1.0, 1e-12);
  EXPECT_NEAR(ahead.y, 3.0, 1e-12);
  EXPECT_NEAR(ahead.theta, kPi / 2, 1e-12);
}

TEST(Pose2D, ToLocalUndoesToParent) {
  const Pose2D frame{-3.0, 4.0, -0.7};
  const Vec2 local{0.3, -1.2};
  const Vec2 back = toLocal(frame, toParent(frame, local));
  EXPECT_NEAR(back.x(), local.x(), 1e-12);
  EXPECT_NEAR(back.y(), local.y(), 1e-12);
  // A point to the robot's left has positive local y.
  const Vec2 left = toLocal(Pose2D{0, 0, kPi / 2}, Vec2{-1.0, 0.0});
  EXPECT_NEAR(left.x(), 0.0, 1e-12);
  EXPECT_NEAR(left.y(), 1.0, 1e-12);
}

}  // namespace
}  // namespace marblebot
