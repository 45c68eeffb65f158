// DRIVE commands: validation (reject the absurd, clamp to the limits), the deadman, and
// differential-drive kinematics to wheel speeds.
#pragma once

#include <optional>

#include "sim/config.h"

namespace marblebot::sim {

struct DriveCommand {
  double linear = 0.0;   // m/s, forward positive
  double angular = 0.0;  // rad/s, counter-clockwise positive
};

// nullopt when the command is NaN, infinite or beyond the reject limits (never applied);
// otherwise the command clamped to |v| <= max_linear, |w| <= max_angular.
std::optional<DriveCommand> validateDrive(const DriveCommand& command, const DriveConfig& limits);

struct WheelSpeeds {
  double left = 0.0;  // rad/s about the wheel's axle (+y of the robot), forward positive
  double right = 0.0;
};

// v_left = v - w b/2, v_right = v + w b/2 with b the track, divided by the wheel radius.
WheelSpeeds wheelSpeeds(const DriveCommand& command, const RobotConfig& robot);

// (v, w) moved towards `target` by at most the acceleration limits times dt.
DriveCommand rampTowards(const DriveCommand& current, const DriveCommand& target,
                         const DriveConfig& limits, double dt);

// The command in force: the last accepted one until it is older than the deadman period
// of simulation time, then a stop.
class DriveState {
 public:
  explicit DriveState(DriveConfig limits) : limits_(limits) {}
  // Returns false (and counts) when the command is rejected.
  bool submit(const DriveCommand& command, double sim_time);
  DriveCommand active(double sim_time) const;
  long rejected() const { return rejected_; }
  void reset();

 private:
  DriveConfig limits_;
  DriveCommand last_;
  double last_time_ = -1e300;
  long rejected_ = 0;
};

}  // namespace marblebot::sim
