// Wheel odometry against the exact kinematics of a differential drive: constant wheel
// rates trace a circular arc, so the integrated pose can be checked in closed form.
#include "sim/odometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace marblebot::sim {
namespace {

OdometryConfig exact() {
  OdometryConfig c;
  c.slip_sigma = 0.0;
  return c;
}

// Wheel rates (rad/s) for a body speed v (m/s) and turn rate w (rad/s).
std::pair<double, double> rates(const RobotConfig& robot, double v, double w) {
  return {(v - w * robot.wheel_y) / robot.wheel_radius,
          (v + w * robot.wheel_y) / robot.wheel_radius};
}

TEST(WheelOdometry, StraightAheadAlongTheHeading) {
  const RobotConfig robot;
  WheelOdometry odom(robot, exact(), Pose2D{1.0, 2.0, std::numbers::pi / 2}, 1);
  const auto [l, r] = rates(robot, 0.5, 0.0);
  for (int k = 0; k < 250; ++k) odom.update(l, r, 0.004);
  EXPECT_NEAR(odom.pose().x, 1.0, 1e-9);
  EXPECT_NEAR(odom.pose().y, 2.5, 1e-9);
  EXPECT_NEAR(odom.pose().theta, std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(odom.linear(), 0.5, 1e-12);
  EXPECT_NEAR(odom.angular(), 0.0, 1e-12);
}

// A left turn at v = 0.5 m/s, w = 1 rad/s for a quarter turn: the axle midpoint moves on a
// circle of radius v/w about the turn centre. Midpoint integration in coarse 20 ms steps
// stays within 0.1 mm of the arc; a heading taken at either end of the step would be
// off by about v·w·dt/2 · t ≈ 8 mm.
TEST(WheelOdometry, ConstantRatesTraceTheExactArc) {
  const RobotConfig robot;
  const double v = 0.5, w = 1.0, dt = 0.02;
  for (const double sign : {1.0, -1.0}) {
    WheelOdometry odom(robot, exact(), Pose2D{}, 1);
    const auto [l, r] = rates(robot, v, sign * w);
    const int steps = static_cast<int>(std::lround(std::numbers::pi / 2 / w / dt));
    for (int k = 0; k < steps; ++k) odom.update(l, r, dt);
    const double t = steps * dt, theta = sign * w * t, radius = v / w;
    // The axle starts at (wheel_x, 0); the turn centre is radius to its side.
    const double ax = robot.wheel_x + radius * std::sin(w * t);
    const double ay = sign * radius * (1.0 - std::cos(w * t));
    const Pose2D p = odom.pose();
    EXPECT_NEAR(p.theta, theta, 1e-12) << "sign " << sign;
    EXPECT_NEAR(p.x, ax - robot.wheel_x * std::cos(theta), 1e-4) << "sign " << sign;
    EXPECT_NEAR(p.y, ay - robot.wheel_x * std::sin(theta), 1e-4) << "sign " << sign;
    EXPECT_NEAR(odom.angular(), sign * w, 1e-12);
  }
}

TEST(WheelOdometry, TurningInPlaceKeepsTheAxleStill) {
  const RobotConfig robot;
  WheelOdometry odom(robot, exact(), Pose2D{}, 1);
  const auto [l, r] = rates(robot, 0.0, 2.0);
  for (int k = 0; k < 100; ++k) odom.update(l, r, 0.004);
  const Pose2D p = odom.pose();
  EXPECT_NEAR(p.theta, 0.8, 1e-12);
  // The centre swings round the axle midpoint, wheel_x behind it.
  EXPECT_NEAR(p.x, robot.wheel_x - robot.wheel_x * std::cos(0.8), 1e-12);
  EXPECT_NEAR(p.y, -robot.wheel_x * std::sin(0.8), 1e-12);
}

TEST(WheelOdometry, ScaleErrorsBendTheEstimateAndSlipIsSeeded) {
  const RobotConfig robot;
  OdometryConfig scaled = exact();
  scaled.right_scale = 1.02;  // right wheel read 2 % fast: it believes it turns left
  WheelOdometry odom(robot, scaled, Pose2D{}, 1);
  const auto [l, r] = rates(robot, 1.0, 0.0);
  for (int k = 0; k < 250; ++k) odom.update(l, r, 0.004);
  // omega = 0.02 · v / (2 wheel_y) over 1 s.
  EXPECT_NEAR(odom.pose().theta, 0.02 * 1.0 / (2 * robot.wheel_y), 1e-9);

  OdometryConfig slip = exact();
  slip.slip_sigma = 0.05;
  WheelOdometry a(robot, slip, Pose2D{}, 7), b(robot, slip, Pose2D{}, 7),
      c(robot, slip, Pose2D{}, 8);
  for (int k = 0; k < 250; ++k) {
    a.update(l, r, 0.004);
    b.update(l, r, 0.004);
    c.update(l, r, 0.004);
  }
  EXPECT_EQ(a.pose().x, b.pose().x) << "same seed, same numbers";
  EXPECT_EQ(a.pose().theta, b.pose().theta);
  EXPECT_GT(std::abs(a.pose().theta - c.pose().theta), 1e-4) << "another seed, another draw";
  EXPECT_NEAR(a.pose().x, 1.0 + 0.0, 0.02) << "zero-mean slip";
}

}  // namespace
}  // namespace marblebot::sim
