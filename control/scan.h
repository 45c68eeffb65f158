// The plain-C++ form of the inputs the controller reads (no LCM in this library): a lidar
// sweep, and the navigation goal. The node copies laser_scan_t / nav_goal_t into these.
#pragma once

#include <cstdint>
#include <vector>

#include "common/geometry.h"
#include "common/laser_scan.h"

namespace marblebot::control {

// One lidar sweep (common/laser_scan.h).
using Scan = LaserScan;

enum class GoalKind { kNone = 0, kWaypoint = 1, kRoom = 2, kMarble = 3 };

struct Goal {
  std::int64_t utime = 0;
  GoalKind kind = GoalKind::kNone;
  Vec2 position = Vec2::Zero();  // world frame, m
  double tolerance = 0.0;        // m; 0 = the controller's default
};

// Why a scan is unusable, or empty when it is fine (checked before any feature work).
const char* scanProblem(const Scan& scan);
// Why a pose (position, heading, velocities) is unusable: not finite. nullptr when fine.
const char* poseProblem(double x, double y, double theta, double v, double omega);
// Why a goal is unusable: a kind outside GoalKind, a position or tolerance not finite, a
// negative tolerance. nullptr when fine. marblebot-control drops (and counts) such
// messages; its fuzz target (test/fuzz/control_messages_fuzz.cc) checks the same way.
const char* goalProblem(int kind, double x, double y, double tolerance);

}  // namespace marblebot::control
