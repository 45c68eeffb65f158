// The plain-C++ form of the inputs the controller reads (no LCM in this library): a lidar
// sweep, and the navigation goal. The node copies laser_scan_t / nav_goal_t into these.
#pragma once

#include <cstdint>
#include <vector>

#include "common/geometry.h"

namespace marblebot::control {

// One sweep in the sensor frame (x forward, y left), counter-clockwise beams. A beam with
// no return reads +infinity (REP 117), so every finite reading is a real hit.
struct Scan {
  std::int64_t utime = 0;
  std::int64_t tick = 0;
  double angle_min = 0.0;        // rad
  double angle_increment = 0.0;  // rad
  double range_min = 0.0;        // m
  double range_max = 10.0;       // m
  Vec2 mount = Vec2::Zero();     // sensor position in the robot frame, m
  std::vector<float> ranges;     // m
};

enum class GoalKind { kNone = 0, kWaypoint = 1, kRoom = 2, kMarble = 3 };

struct Goal {
  std::int64_t utime = 0;
  GoalKind kind = GoalKind::kNone;
  Vec2 position = Vec2::Zero();  // world frame, m
  double tolerance = 0.0;        // m; 0 = the controller's default
};

// Why a scan is unusable, or empty when it is fine (checked before any feature work).
const char* scanProblem(const Scan& scan);

}  // namespace marblebot::control
