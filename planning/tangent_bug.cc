#include "planning/tangent_bug.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace marblebot::planning {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
Vec2 rotate(const Vec2& v, double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}
}  // namespace

const char* bugVariantName(BugVariant variant) {
  return variant == BugVariant::kGreedy ? "greedy" : "classic";
}

const char* bugModeName(BugMode mode) {
  switch (mode) {
    case BugMode::kMotionToGoal:
      return "motion-to-goal";
    case BugMode::kBoundaryFollowing:
      return "boundary-following";
    case BugMode::kArrived:
      return "arrived";
    case BugMode::kUnreachable:
      return "unreachable";
  }
  return "?";
}

TangentBug::TangentBug(const TangentBugConfig& config, const Vec2& goal)
    : config_(config), goal_(goal), best_heuristic_(kInf) {}

std::vector<TangentBug::Beam> TangentBug::beams(const LaserScan& scan, const Pose2D& pose) {
  std::vector<Beam> out;
  out.reserve(scan.ranges.size());
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double angle =
        pose.theta + scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const double r = scan.ranges[i];
    const bool hit = std::isfinite(r) && r < scan.range_max;
    out.push_back({{std::cos(angle), std::sin(angle)},
                   hit ? std::max(r, scan.range_min) : scan.range_max,
                   hit});
  }
  return out;
}

// No hit inside the band of half-width `clearance` from `from` towards `to` (or as far
// along it as the lidar reaches), and `to` inside the field of view: beams cover it.
bool TangentBug::corridorFree(const std::vector<Beam>& beams, const Vec2& from,
                              const Vec2& to) const {
  const Vec2 d = to - from;
  const double length = d.norm();
  if (length < 1e-6) return true;
  const Vec2 u = d / length;
  bool covered = false;
  double reach = 0.0;
  for (const Beam& b : beams) {
    reach = std::max(reach, b.range);
    if (b.direction.dot(u) > std::cos(0.05)) covered = true;
    if (!b.hit) continue;
    const Vec2 p = from + b.range * b.direction;
    const double along = (p - from).dot(u);
    if (along > 0.0 && along < std::min(length, reach) + config_.clearance &&
        std::abs(cross(u, p - from)) < config_.clearance) {
      return false;
    }
  }
  return covered;
}

Vec2 TangentBug::towards(const Vec2& robot, const Vec2& target) const {
  const Vec2 d = target - robot;
  const double n = d.norm();
  if (n < 1e-9 || n >= config_.lookahead) return target;
  return robot + d / n * config_.lookahead;
}

// The sensed boundary point (a hit in view) closest to the goal.
double TangentBug::reachDistance(const std::vector<Beam>& beams, const Vec2& sensor) const {
  double best = kInf;
  for (const Beam& b : beams) {
    if (b.hit) best = std::min(best, (sensor + b.range * b.direction - goal_).norm());
  }
  return best;
}

BugStep TangentBug::step(const LaserScan& scan, const Pose2D& pose) {
  BugStep out;
  const Vec2 robot = pose.position();
  if ((robot - goal_).norm() < config_.goal_tolerance) mode_ = BugMode::kArrived;
  if (mode_ == BugMode::kArrived || mode_ == BugMode::kUnreachable) {
    out.mode = mode_;
    out.waypoint = goal_;
    out.final = true;
    out.tolerance = config_.goal_tolerance;
    return out;
  }
  const Vec2 sensor = toParent(pose, scan.mount);
  heading_ = {std::cos(pose.theta), std::sin(pose.theta)};
  const auto bs = beams(scan, pose);
  if (mode_ == BugMode::kBoundaryFollowing) {
    out = followBoundary(bs, sensor, robot);
    if (mode_ == BugMode::kBoundaryFollowing || mode_ == BugMode::kUnreachable) return out;
  }
  return motionToGoal(bs, sensor, robot);
}

BugStep TangentBug::motionToGoal(const std::vector<Beam>& bs, const Vec2& sensor,
                                 const Vec2& robot) {
  BugStep out;
  out.mode = BugMode::kMotionToGoal;
  const double to_goal = (goal_ - robot).norm();
  if (corridorFree(bs, sensor, goal_)) {
    out.waypoint = goal_;
    out.final = true;
    out.tolerance = config_.goal_tolerance;
    best_heuristic_ = std::min(best_heuristic_, to_goal);
    return out;
  }
  // Endpoints of range discontinuities, each pushed `clearance` towards its free side.
  double best = kInf;
  Vec2 chosen = goal_;
  const Vec2 goal_dir = (goal_ - robot).normalized();
  const bool circle = config_.memory > 0.0;  // the polar profile closes on itself
  for (std::size_t i = 0; i + (circle ? 0 : 1) < bs.size(); ++i) {
    const Beam& a = bs[i];
    const Beam& b = bs[(i + 1) % bs.size()];
    if (std::abs(a.range - b.range) < config_.jump) continue;
    const bool a_near = a.range < b.range;
    const Beam& near = a_near ? a : b;
    if (!near.hit) continue;
    // The free side lies towards the far beam: counter-clockwise when the far beam is b.
    const double side = a_near ? 1.0 : -1.0;
    const double swing = std::atan2(config_.clearance, near.range);
    const Vec2 n = sensor + near.range * rotate(near.direction, side * swing);
    const double h = (n - robot).norm() + (goal_ - n).norm();
    if (h < best) {
      best = h;
      chosen = n;
    }
  }
  if (!std::isfinite(best)) {
    // No edge in view (walled in, or the goal behind): turn towards the goal.
    out.waypoint = towards(robot, goal_);
    return out;
  }
  const int turn = cross(goal_dir, chosen - robot) >= 0.0 ? 1 : -1;
  if (config_.variant == BugVariant::kClassic && best > best_heuristic_ + config_.minimum_rise) {
    // A local minimum: follow this obstacle, keeping on turning the way we last turned
    // (turning left around it puts it on the right).
    mode_ = BugMode::kBoundaryFollowing;
    follow_side_ = -last_turn_;
    d_followed_ = reachDistance(bs, sensor);
    follow_start_ = robot;
    last_robot_ = robot;
    followed_ = 0.0;
    return followBoundary(bs, sensor, robot);
  }
  last_turn_ = turn;
  best_heuristic_ = std::min(best_heuristic_, best);
  out.waypoint = towards(robot, chosen);
  return out;
}

BugStep TangentBug::followBoundary(const std::vector<Beam>& bs, const Vec2& sensor,
                                   const Vec2& robot) {
  BugStep out;
  out.mode = BugMode::kBoundaryFollowing;
  followed_ += (robot - last_robot_).norm();
  last_robot_ = robot;
  // The followed obstacle: the nearest hit on its side (or ahead).
  const Vec2 heading = heading_;
  double nearest = kInf;
  Vec2 wall = robot;
  for (const Beam& b : bs) {
    if (!b.hit) continue;
    const double bearing = std::atan2(cross(heading, b.direction), heading.dot(b.direction));
    if (follow_side_ * bearing < -0.5) continue;  // the other side
    if (b.range < nearest) {
      nearest = b.range;
      wall = sensor + b.range * b.direction;
    }
  }
  if (!std::isfinite(nearest)) {
    // Lost the wall: turn towards its side until it is back in view.
    mode_ = BugMode::kBoundaryFollowing;
    out.waypoint = robot + config_.follow_lookahead * rotate(heading, follow_side_ * 1.0);
    return out;
  }
  // Leave when the goal is in free view, or the boundary in view now comes nearer the
  // goal than any seen since following began (d_reach < d_followed).
  const double d_reach = reachDistance(bs, sensor);
  const bool settled = followed_ >= config_.min_follow;
  if (corridorFree(bs, sensor, goal_) ||
      (settled && d_reach < d_followed_ - config_.leave_margin)) {
    mode_ = BugMode::kMotionToGoal;
    best_heuristic_ = kInf;
    return out;  // the caller continues with motion to goal
  }
  d_followed_ = std::min(d_followed_, d_reach);
  if (followed_ > config_.loop_min_travel && (robot - follow_start_).norm() < config_.loop_radius) {
    mode_ = BugMode::kUnreachable;
    out.mode = mode_;
    out.waypoint = robot;
    out.final = true;
    return out;
  }
  // Along the wall's tangent, steering in or out to hold follow_distance.
  const Vec2 normal = (robot - wall).normalized();  // from the wall to the robot
  const Vec2 tangent = rotate(normal, follow_side_ * std::numbers::pi / 2.0);
  const double error = std::clamp((robot - wall).norm() - config_.follow_distance, -1.0, 1.0);
  const Vec2 direction = (tangent - error * normal).normalized();
  out.waypoint = robot + config_.follow_lookahead * direction;
  out.tolerance = config_.goal_tolerance;
  return out;
}

}  // namespace marblebot::planning
