#include "sim/drive.h"

#include <algorithm>
#include <cmath>

namespace marblebot::sim {

std::optional<DriveCommand> validateDrive(const DriveCommand& c, const DriveConfig& limits) {
  if (!std::isfinite(c.linear) || !std::isfinite(c.angular)) return std::nullopt;
  if (std::fabs(c.linear) > limits.reject_linear) return std::nullopt;
  if (std::fabs(c.angular) > limits.reject_angular) return std::nullopt;
  return DriveCommand{std::clamp(c.linear, -limits.max_linear, limits.max_linear),
                      std::clamp(c.angular, -limits.max_angular, limits.max_angular)};
}

WheelSpeeds wheelSpeeds(const DriveCommand& c, const RobotConfig& robot) {
  const double half_track = robot.wheel_y;
  return {(c.linear - c.angular * half_track) / robot.wheel_radius,
          (c.linear + c.angular * half_track) / robot.wheel_radius};
}

DriveCommand rampTowards(const DriveCommand& current, const DriveCommand& target,
                         const DriveConfig& limits, double dt) {
  const double dv = limits.max_linear_accel * dt, dw = limits.max_angular_accel * dt;
  return {current.linear + std::clamp(target.linear - current.linear, -dv, dv),
          current.angular + std::clamp(target.angular - current.angular, -dw, dw)};
}

bool DriveState::submit(const DriveCommand& command, double sim_time) {
  const auto valid = validateDrive(command, limits_);
  if (!valid) {
    ++rejected_;
    return false;
  }
  last_ = *valid;
  last_time_ = sim_time;
  return true;
}

DriveCommand DriveState::active(double sim_time) const {
  // A small tolerance so a command is still in force at exactly deadman seconds.
  if (sim_time - last_time_ > limits_.deadman + 1e-9) return {};
  return last_;
}

void DriveState::reset() {
  last_ = {};
  last_time_ = -1e300;
  rejected_ = 0;
}

}  // namespace marblebot::sim
