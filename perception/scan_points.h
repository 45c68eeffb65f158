// Lidar preprocessing: a raw sweep becomes Cartesian points (robot and world frames)
// grouped into contiguous segments. Everything downstream (lines, marbles, the map)
// works on these points, so the no-return convention (+infinity) is handled once here.
#pragma once

#include <vector>

#include "common/geometry.h"
#include "common/laser_scan.h"

namespace marblebot::perception {

// A sweep as the sensor reports it (common/laser_scan.h: laser_scan_t without the LCM).
using Scan = LaserScan;

struct ScanPoint {
  int beam = 0;        // index into Scan::ranges
  double angle = 0.0;  // beam angle in the sensor frame, rad
  double range = 0.0;  // m, from the sensor
  Vec2 robot;          // robot frame
  Vec2 world;          // world frame
};

// A run of consecutive valid beams with no range jump and no angular gap.
using Segment = std::vector<ScanPoint>;

struct SegmentConfig {
  double gap_factor = 1.25;  // a gap > gap_factor × beam spacing starts a segment (the seed)
  double jump_abs = 0.20;    // m; |Δrange| > jump_abs + jump_rel × range starts a segment
  double jump_rel = 0.10;
};

// Valid beams only: finite, inside [range_min, range_max] (readings at range_max are kept
// only when finite, i.e. a real return).
std::vector<ScanPoint> scanPoints(const Scan& scan, const Pose2D& robot);

// Sensor-frame angles of the beams that saw nothing: +inf or beyond range_max (an open
// view up to range_max). NaN (no reading) and readings below range_min say nothing.
std::vector<double> noReturnAngles(const Scan& scan);

// Splits ordered points at angle gaps (dropped beams) and range jumps.
std::vector<Segment> splitSegments(const std::vector<ScanPoint>& points, double angle_increment,
                                   const SegmentConfig& config = {});

}  // namespace marblebot::perception
