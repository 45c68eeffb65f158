// One lidar sweep as plain C++ (no LCM): what perception and control both read. Nodes
// fill it from laser_scan_t (common/scan_message.h); in-process runs from the simulator's
// lidar (sim::makeLaserScan).
#pragma once

#include <cstdint>
#include <vector>

#include "common/geometry.h"

namespace marblebot {

// Sensor frame: x forward, y left, counter-clockwise beams. A beam with no return reads
// +infinity (REP 117), so every finite reading is a real hit.
struct LaserScan {
  std::int64_t utime = 0;
  std::int64_t tick = 0;
  double angle_min = 0.0;        // rad, first beam
  double angle_increment = 0.0;  // rad between beams
  double range_min = 0.0;        // m
  double range_max = 10.0;       // m
  Vec2 mount = Vec2::Zero();     // sensor position in the robot frame, m
  double mount_height = 0.4;     // m above the floor (the course's lidar; messages carry theirs)
  std::vector<float> ranges;     // m
};

}  // namespace marblebot
