// Wheel odometry: the pose integrated from the wheels' measured angular velocities, with
// per-step multiplicative slip noise and a per-wheel scale error, as a real encoder-based
// estimate drifts. It starts at the robot's start pose in the world frame.
#pragma once

#include <random>

#include "common/geometry.h"
#include "sim/config.h"

namespace marblebot::sim {

class WheelOdometry {
 public:
  WheelOdometry(const RobotConfig& robot, const OdometryConfig& config, Pose2D start,
                std::uint64_t seed);

  // One integration step of `dt` seconds with the wheels' angular rates (rad/s).
  void update(double left_rate, double right_rate, double dt);

  // The robot centre's estimated pose (the axle midpoint is wheel_x ahead of it).
  Pose2D pose() const;
  double linear() const { return v_; }
  double angular() const { return omega_; }

 private:
  RobotConfig robot_;
  OdometryConfig config_;
  Pose2D axle_;  // estimated pose of the axle midpoint
  double v_ = 0.0, omega_ = 0.0;
  std::mt19937_64 rng_;
};

}  // namespace marblebot::sim
