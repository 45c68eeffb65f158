#include "sim/odometry.h"

#include <cmath>

#include "common/rng.h"

namespace marblebot::sim {

WheelOdometry::WheelOdometry(const RobotConfig& robot, const OdometryConfig& config, Pose2D start,
                             std::uint64_t seed)
    : robot_(robot), config_(config), rng_(seed) {
  axle_ = compose(start, Pose2D{robot.wheel_x, 0.0, 0.0});
}

void WheelOdometry::update(double left_rate, double right_rate, double dt) {
  double left = left_rate * robot_.wheel_radius * config_.left_scale;
  double right = right_rate * robot_.wheel_radius * config_.right_scale;
  if (config_.slip_sigma > 0.0) {
    left *= 1.0 + config_.slip_sigma * standardNormal(rng_);
    right *= 1.0 + config_.slip_sigma * standardNormal(rng_);
  }
  v_ = 0.5 * (left + right);
  omega_ = (right - left) / (2.0 * robot_.wheel_y);
  // Midpoint integration: exact enough at 250 Hz, and cheap.
  const double mid = axle_.theta + 0.5 * omega_ * dt;
  axle_.x += v_ * std::cos(mid) * dt;
  axle_.y += v_ * std::sin(mid) * dt;
  axle_.theta = wrapAngle(axle_.theta + omega_ * dt);
}

Pose2D WheelOdometry::pose() const { return compose(axle_, Pose2D{-robot_.wheel_x, 0.0, 0.0}); }

}  // namespace marblebot::sim
