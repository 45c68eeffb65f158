#include "perception/scan_points.h"

#include <cmath>

namespace marblebot::perception {

std::vector<ScanPoint> scanPoints(const Scan& scan, const Pose2D& robot) {
  std::vector<ScanPoint> points;
  points.reserve(scan.ranges.size());
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double range = scan.ranges[i];
    // NaN and ±inf are no returns; out-of-band readings are treated the same way.
    if (!std::isfinite(range) || range < scan.range_min || range > scan.range_max) continue;
    ScanPoint p;
    p.beam = static_cast<int>(i);
    p.angle = scan.angle_min + scan.angle_increment * static_cast<double>(i);
    p.range = range;
    p.robot = scan.mount + range * Vec2(std::cos(p.angle), std::sin(p.angle));
    p.world = toParent(robot, p.robot);
    points.push_back(p);
  }
  return points;
}

std::vector<double> noReturnAngles(const Scan& scan) {
  std::vector<double> angles;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double range = scan.ranges[i];
    if (range > scan.range_max)  // false for NaN; true for +inf
      angles.push_back(scan.angle_min + scan.angle_increment * static_cast<double>(i));
  }
  return angles;
}

std::vector<Segment> splitSegments(const std::vector<ScanPoint>& points, double angle_increment,
                                   const SegmentConfig& config) {
  std::vector<Segment> segments;
  const double max_gap = config.gap_factor * std::abs(angle_increment);
  for (std::size_t i = 0; i < points.size(); ++i) {
    bool fresh = segments.empty();
    if (!fresh) {
      const ScanPoint& prev = points[i - 1];
      const ScanPoint& cur = points[i];
      const bool gap = std::abs(cur.angle - prev.angle) > max_gap;
      const double near = std::min(cur.range, prev.range);
      const bool jump = std::abs(cur.range - prev.range) > config.jump_abs + config.jump_rel * near;
      fresh = gap || jump;
    }
    if (fresh) segments.emplace_back();
    segments.back().push_back(points[i]);
  }
  return segments;
}

}  // namespace marblebot::perception
