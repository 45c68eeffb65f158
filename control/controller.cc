#include "control/controller.h"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace marblebot::control {
namespace {

std::vector<std::string> names(const auto& list) {
  return std::vector<std::string>(std::begin(list), std::end(list));
}

enum Input : std::size_t {
  kObstacleDistance,
  kObstacleBearing,
  kFront,
  kLeftSpace,
  kRightSpace,
  kGoalDistance,
  kGoalBearing,
  kMarble
};
enum Output : std::size_t { kLinear, kAngular };

}  // namespace

FuzzyController::FuzzyController(ControllerConfig config)
    : config_(std::move(config)),
      engine_(config_.engine_path, names(kInputNames), names(kOutputNames)) {}

DriveCommand FuzzyController::clampToLimits(double linear, double angular) const {
  // No rule fired (engine default nan): standing still is the only safe answer.
  if (!std::isfinite(linear)) linear = 0.0;
  if (!std::isfinite(angular)) angular = 0.0;
  return {std::clamp(linear, -config_.limits.max_linear, config_.limits.max_linear),
          std::clamp(angular, -config_.limits.max_angular, config_.limits.max_angular)};
}

DriveCommand FuzzyController::evaluate(const ScanFeatures& scan, const GoalFeatures& goal) {
  engine_.setInput(kObstacleDistance, scan.obstacle_distance);
  engine_.setInput(kObstacleBearing, scan.obstacle_bearing);
  engine_.setInput(kFront, scan.front);
  engine_.setInput(kLeftSpace, scan.left_space);
  engine_.setInput(kRightSpace, scan.right_space);
  engine_.setInput(kGoalDistance, goal.distance);
  engine_.setInput(kGoalBearing, goal.bearing);
  engine_.setInput(kMarble, goal.marble ? 1.0 : 0.0);
  engine_.process();
  return clampToLimits(engine_.output(kLinear), engine_.output(kAngular));
}

ControlStep FuzzyController::step(const Scan& scan, const Pose2D& pose, const Goal& goal) {
  ControlStep out;
  out.goal = goalFeatures(pose, goal, config_.marble_radius);
  std::optional<ExcludedCircle> excluded;
  if (out.goal.marble) {
    // The goal marble is an obstacle in the scan; its beams must not push us away from it.
    excluded = ExcludedCircle{out.goal.local, config_.marble_radius + config_.scan.exclude_margin};
  }
  out.scan = extractScanFeatures(scan, config_.scan, excluded);
  const double tolerance = goal.tolerance > 0.0 ? goal.tolerance : config_.default_tolerance;
  out.arrived = !out.goal.marble && out.goal.distance <= tolerance;
  if (!out.arrived) out.drive = evaluate(out.scan, out.goal);
  return out;
}

}  // namespace marblebot::control
