// Tangent bug (Kamon, Rivlin & Rimon 1998) from the lidar alone: no map. Stepped once per
// SCAN with the robot's pose and the goal, it returns a waypoint for the fuzzy
// obstacle-goal controller (control/), which does the local avoidance.
//
// Motion to goal: when the corridor of half-width `clearance` towards the goal is free of
// hits (up to the goal or the lidar's range), head for the goal; otherwise head for the
// endpoint n of a range discontinuity (an obstacle edge, pushed `clearance` to its free
// side) that minimises d(x, n) + d(n, goal). That alone is the seed's greedy variant
// (its section 3.3: always the endpoint with the least heuristic, never boundary
// following). The classic variant adds boundary following: when the least heuristic
// rises by `minimum_rise` above its best (a local minimum), follow the obstacle on the
// side of the last motion-to-goal turn, until d_reach (the closest point to the goal in
// free view) < d_followed (the closest the followed boundary came to the goal), or a full
// loop says the goal cannot be reached.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "common/geometry.h"
#include "common/laser_scan.h"

namespace marblebot::planning {

enum class BugVariant { kGreedy, kClassic };
const char* bugVariantName(BugVariant variant);

struct TangentBugConfig {
  BugVariant variant = BugVariant::kClassic;
  double clearance = 0.7;         // m, half-width of the free corridor; edge offset
  double jump = 1.0;              // m, range step that makes a discontinuity
  double lookahead = 3.0;         // m, waypoints at least this far (the controller's "far")
  double follow_distance = 1.0;   // m, wall distance while boundary following
  double follow_lookahead = 1.5;  // m
  double minimum_rise = 1.0;      // m, heuristic rise that flags a local minimum
  double leave_margin = 0.3;      // m, d_reach must beat d_followed by this
  double min_follow = 1.5;        // m followed before leaving is considered (no flip-flop)
  double loop_radius = 1.0;       // m, back this near the follow start ⇒ a loop ...
  double loop_min_travel = 8.0;   // m ... once at least this far followed
  double goal_tolerance = 0.3;    // m
  // The lidar sees 260°: hits from the last `memory` seconds of scans fill the blind
  // sector behind the robot (a 1° polar profile around it), so an opening just passed is
  // still an endpoint. 0 = the current scan only, as the seed.
  double memory = 0.0;  // s
};

enum class BugMode { kMotionToGoal, kBoundaryFollowing, kArrived, kUnreachable };
const char* bugModeName(BugMode mode);

struct BugStep {
  BugMode mode = BugMode::kMotionToGoal;
  Vec2 waypoint = Vec2::Zero();  // world, the GOAL position to publish
  double tolerance = 0.3;        // the GOAL's tolerance
  bool final = false;            // waypoint is the goal itself
};

class TangentBug {
 public:
  TangentBug(const TangentBugConfig& config, const Vec2& goal);

  BugStep step(const LaserScan& scan, const Pose2D& pose);
  BugMode mode() const { return mode_; }
  const Vec2& goal() const { return goal_; }

 private:
  struct Beam {
    Vec2 direction;  // world unit vector
    double range;    // m, range_max where there was no return
    bool hit;        // a finite return
  };
  std::vector<Beam> beams(const LaserScan& scan, const Pose2D& pose);
  bool corridorFree(const std::vector<Beam>& beams, const Vec2& from, const Vec2& to) const;
  BugStep motionToGoal(const std::vector<Beam>& beams, const Vec2& sensor, const Vec2& robot);
  BugStep followBoundary(const std::vector<Beam>& beams, const Vec2& sensor, const Vec2& robot);
  double reachDistance(const std::vector<Beam>& beams, const Vec2& sensor) const;
  Vec2 towards(const Vec2& robot, const Vec2& target) const;

  TangentBugConfig config_;
  Vec2 goal_;
  BugMode mode_ = BugMode::kMotionToGoal;
  double best_heuristic_;
  int last_turn_ = 1;    // +1: last endpoint left of the goal line, -1: right
  int follow_side_ = 1;  // +1: obstacle on the left, -1: on the right
  double d_followed_ = 0.0;
  Vec2 follow_start_ = Vec2::Zero();
  Vec2 last_robot_ = Vec2::Zero();
  double followed_ = 0.0;  // m travelled while following
  Vec2 heading_ = Vec2(1.0, 0.0);
  std::deque<std::pair<std::int64_t, Vec2>> memory_;  // (utime, world hit)
};

}  // namespace marblebot::planning
