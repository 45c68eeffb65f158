#include "control/scan_features.h"

#include <algorithm>
#include <cmath>

namespace marblebot::control {

const char* poseProblem(double x, double y, double theta, double v, double omega) {
  const bool finite = std::isfinite(x) && std::isfinite(y) && std::isfinite(theta) &&
                      std::isfinite(v) && std::isfinite(omega);
  return finite ? nullptr : "pose is not finite";
}

const char* goalProblem(int kind, double x, double y, double tolerance) {
  if (kind < static_cast<int>(GoalKind::kNone) || kind > static_cast<int>(GoalKind::kMarble)) {
    return "unknown kind";
  }
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(tolerance) || tolerance < 0.0) {
    return "position or tolerance is not valid";
  }
  return nullptr;
}

const char* scanProblem(const Scan& scan) {
  if (scan.ranges.empty()) return "no beams";
  if (!std::isfinite(scan.angle_min)) return "angle_min is not finite";
  if (!std::isfinite(scan.angle_increment) || scan.angle_increment <= 0.0) {
    return "angle_increment must be positive";
  }
  if (!scan.mount.allFinite()) return "mount is not finite";
  if (!std::isfinite(scan.range_max) || scan.range_max <= 0.0) return "range_max must be positive";
  return nullptr;
}

namespace {

// Sector means add a beam's free range, capped; a beam with no return is fully free.
struct SectorMean {
  double sum = 0.0;
  int count = 0;
  void add(double free) {
    sum += free;
    ++count;
  }
  double mean(double empty_value) const { return count ? sum / count : empty_value; }
};

}  // namespace

ScanFeatures extractScanFeatures(const Scan& scan, const ScanFeatureConfig& config,
                                 const std::optional<ExcludedCircle>& excluded) {
  ScanFeatures f;
  f.obstacle_distance = config.max_range;
  f.front = config.max_range;
  SectorMean left;
  SectorMean right;
  const double exclude_r2 = excluded ? excluded->radius * excluded->radius : -1.0;

  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double angle = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const double range = scan.ranges[i];
    if (std::isnan(range)) continue;  // not a reading at all
    const bool hit = std::isfinite(range);
    // A hit closer than range_min is still a hit (the sensor clamps it there).
    const double r = hit ? std::max(range, scan.range_min) : 0.0;
    const Vec2 dir(std::cos(angle), std::sin(angle));
    const Vec2 point = scan.mount + r * dir;
    const bool is_excluded =
        hit && excluded && (point - excluded->centre).squaredNorm() <= exclude_r2;
    const bool obstacle = hit && !is_excluded;

    // Free range along the beam, as seen from the robot centre's bearing sectors.
    const double free = obstacle ? std::min(point.norm(), config.max_range) : config.max_range;
    if (angle >= config.side_min_angle && angle <= config.side_max_angle) left.add(free);
    if (angle <= -config.side_min_angle && angle >= -config.side_max_angle) right.add(free);

    if (is_excluded) ++f.beams_excluded;
    if (!obstacle) continue;
    ++f.beams_used;
    const double distance = point.norm();
    if (distance < f.obstacle_distance) {
      f.obstacle_distance = distance;
      f.obstacle_bearing = std::atan2(point.y(), point.x());
    }
    if (point.x() > 0.0 && std::abs(point.y()) <= config.front_half_width) {
      f.front = std::min(f.front, point.x());
    }
  }
  f.obstacle_distance = std::min(f.obstacle_distance, config.max_range);
  f.front = std::min(f.front, config.max_range);
  f.left_space = left.mean(config.max_range);
  f.right_space = right.mean(config.max_range);
  return f;
}

}  // namespace marblebot::control
