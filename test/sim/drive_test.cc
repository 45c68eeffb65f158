#include "sim/drive.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace marblebot::sim {
namespace {

TEST(DriveTest, ClampsToTheLimits) {
  const DriveConfig limits;
  const auto c = validateDrive({5.0, -3.0}, limits);
  ASSERT_TRUE(c);
  EXPECT_DOUBLE_EQ(c->linear, 1.2);
  EXPECT_DOUBLE_EQ(c->angular, -2.0);
  const auto inside = validateDrive({0.3, 0.1}, limits);
  ASSERT_TRUE(inside);
  EXPECT_DOUBLE_EQ(inside->linear, 0.3);
  EXPECT_DOUBLE_EQ(inside->angular, 0.1);
}

TEST(DriveTest, RejectsNanInfiniteAndAbsurd) {
  const DriveConfig limits;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(validateDrive({nan, 0.0}, limits));
  EXPECT_FALSE(validateDrive({0.0, nan}, limits));
  EXPECT_FALSE(validateDrive({inf, 0.0}, limits));
  EXPECT_FALSE(validateDrive({0.0, -inf}, limits));
  EXPECT_FALSE(validateDrive({101.0, 0.0}, limits));
  EXPECT_FALSE(validateDrive({0.0, -150.0}, limits));
  EXPECT_TRUE(validateDrive({99.0, 0.0}, limits));  // clamped, not absurd
  // The reject limits themselves are still commands (clamped), either sign.
  for (const double sign : {1.0, -1.0}) {
    EXPECT_TRUE(validateDrive({sign * limits.reject_linear, 0.0}, limits)) << sign;
    EXPECT_TRUE(validateDrive({0.0, sign * limits.reject_angular}, limits)) << sign;
  }
}

TEST(DriveTest, DifferentialDriveKinematics) {
  const RobotConfig robot;
  const auto straight = wheelSpeeds({1.1, 0.0}, robot);
  EXPECT_DOUBLE_EQ(straight.left, 10.0);
  EXPECT_DOUBLE_EQ(straight.right, 10.0);
  // Turning left (counter-clockwise): the right wheel runs faster.
  const auto spin = wheelSpeeds({0.0, 1.0}, robot);
  EXPECT_NEAR(spin.right, 0.17 / 0.11, 1e-12);
  EXPECT_NEAR(spin.left, -0.17 / 0.11, 1e-12);
}

TEST(DriveTest, DeadmanStopsAfterHalfASecond) {
  DriveState state{DriveConfig{}};
  EXPECT_TRUE(state.submit({1.0, 0.5}, 10.0));
  EXPECT_DOUBLE_EQ(state.active(10.0).linear, 1.0);
  EXPECT_DOUBLE_EQ(state.active(10.5).linear, 1.0);
  EXPECT_DOUBLE_EQ(state.active(10.51).linear, 0.0);
  EXPECT_DOUBLE_EQ(state.active(10.51).angular, 0.0);
}

TEST(DriveTest, RejectedCommandIsCountedAndNotApplied) {
  DriveState state{DriveConfig{}};
  ASSERT_TRUE(state.submit({0.4, 0.0}, 1.0));
  EXPECT_FALSE(state.submit({std::nan(""), 0.0}, 1.1));
  EXPECT_FALSE(state.submit({1e6, 0.0}, 1.2));
  EXPECT_EQ(state.rejected(), 2);
  EXPECT_DOUBLE_EQ(state.active(1.2).linear, 0.4);
  // The rejected commands did not refresh the deadman either.
  EXPECT_DOUBLE_EQ(state.active(1.55).linear, 0.0);
}

}  // namespace
}  // namespace marblebot::sim
