// The fuzzy controller: one FuzzyLite engine (control/obstacle_goal.fll) whose rules blend
// obstacle avoidance and goal seeking into linear and angular velocity. This class only
// reduces the inputs to features, runs the engine, and clamps to the drive limits; the
// behaviour itself lives in the .fll file (edit it, no recompiling).
#pragma once

#include <string>

#include "common/geometry.h"
#include "control/fuzzy_engine.h"
#include "control/goal_features.h"
#include "control/scan.h"
#include "control/scan_features.h"

namespace marblebot::control {

struct DriveLimits {
  double max_linear = 1.2;   // m/s
  double max_angular = 2.0;  // rad/s
};

struct ControllerConfig {
  std::string engine_path;  // the .fll file
  DriveLimits limits;
  ScanFeatureConfig scan;
  double marble_radius = 0.5;      // m; nav_goal_t carries no radius (world marble spec)
  double default_tolerance = 0.3;  // m, when a goal says 0
};

struct DriveCommand {
  double linear = 0.0;   // m/s
  double angular = 0.0;  // rad/s
};

struct ControlStep {
  DriveCommand drive;
  ScanFeatures scan;
  GoalFeatures goal;
  bool arrived = false;  // inside the goal tolerance (never for a marble: drive into it)
};

// The engine's variable names: the contract between this code and every .fll it loads.
inline constexpr const char* kInputNames[] = {
    "obstacle_distance", "obstacle_bearing", "front",        "left_space",
    "right_space",       "goal_distance",    "goal_bearing", "marble"};
inline constexpr const char* kOutputNames[] = {"linear", "angular"};

class FuzzyController {
 public:
  // Throws InputError naming the .fll on a missing, unparsable or not-ready engine.
  explicit FuzzyController(ControllerConfig config);

  const ControllerConfig& config() const { return config_; }

  // One control period: the scan taken at `pose`, towards `goal` (kind must not be kNone).
  ControlStep step(const Scan& scan, const Pose2D& pose, const Goal& goal);
  // The engine alone, on given features (what the unit tests and plots drive).
  DriveCommand evaluate(const ScanFeatures& scan, const GoalFeatures& goal);

 private:
  DriveCommand clampToLimits(double linear, double angular) const;

  ControllerConfig config_;
  FuzzyEngine engine_;
};

}  // namespace marblebot::control
