// Projection onto a path and the carrot-following waypoint stream (path_planner.h).
#include <algorithm>
#include <cmath>
#include <limits>

#include "planning/path_planner.h"

namespace marblebot::planning {

PathProjection projectOntoPath(const std::vector<Vec2>& path, const Vec2& p) {
  PathProjection best;
  if (path.empty()) return best;
  best.closest = path.front();
  best.distance = (p - path.front()).norm();
  double along = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec2 d = path[i + 1] - path[i];
    const double len = d.norm();
    const double t = len > 0.0 ? std::clamp((p - path[i]).dot(d) / (len * len), 0.0, 1.0) : 0.0;
    const Vec2 q = path[i] + t * d;
    const double dist = (p - q).norm();
    if (dist < best.distance) {
      best.segment = i;
      best.closest = q;
      best.distance = dist;
      best.progress = along + t * len;
    }
    along += len;
  }
  best.remaining = along - best.progress;
  return best;
}

namespace {

// The point `s` metres along the path (clamped to its ends).
Vec2 pointAt(const std::vector<Vec2>& path, double s) {
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double len = (path[i + 1] - path[i]).norm();
    if (s <= len) return path[i] + (len > 0.0 ? s / len : 0.0) * (path[i + 1] - path[i]);
    s -= len;
  }
  return path.back();
}

}  // namespace

Vec2 lookaheadPoint(const std::vector<Vec2>& path, const Vec2& p, double lookahead) {
  if (path.empty()) return p;
  return pointAt(path, projectOntoPath(path, p).progress + lookahead);
}

PathFollower::PathFollower(std::vector<Vec2> path, Config config, Clearance clearance)
    : path_(std::move(path)), config_(config), clearance_(std::move(clearance)) {}

double PathFollower::lineClearance(const Vec2& a, const Vec2& b) const {
  constexpr double kStep = 0.05;         // m: a cell of the finest project maps
  constexpr double kMaxLength = 1000.0;  // m: longer than any map
  // A line from an absurd pose (a pose at 1e40 m, found by fuzz_planner_messages) has no
  // known clearance: zero, so the carrot is pulled back, and no int overflow or endless walk.
  const double length = (b - a).norm();
  if (!(length <= kMaxLength)) return 0.0;
  const int n = std::max(1, static_cast<int>(std::ceil(length / kStep)));
  double least = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i) least = std::min(least, clearance_(a + (b - a) * (i / double(n))));
  return least;
}

double PathFollower::sightedCarrot(const Vec2& robot, double carrot) const {
  constexpr double kStep = 0.1;      // m along the path per pull-back
  constexpr double kMinAhead = 0.5;  // m: nearer, the controller would call it reached
  // What the path itself keeps over the stretch (a narrow passage is as clear as it is),
  // and what the robot has where it stands, bound what the line can be asked to keep.
  double path_clear = clearance_(robot);
  for (double s = progress_; s <= carrot; s += kStep) {
    path_clear = std::min(path_clear, clearance_(pointAt(path_, s)));
  }
  const double need = std::min(config_.sight_clearance, path_clear) - 0.01;
  while (carrot - kStep >= progress_ + kMinAhead &&
         lineClearance(robot, pointAt(path_, carrot)) < need) {
    carrot -= kStep;
  }
  return carrot;
}

PathFollower::Step PathFollower::step(const Vec2& robot) {
  Step out;
  if (path_.empty()) {
    out.waypoint = robot;
    out.final = true;
    out.tolerance = config_.goal_tolerance;
    return out;
  }
  const double total = polylineLength(path_);
  const PathProjection at = projectOntoPath(path_, robot);
  // Monotone progress: a path that doubles back near itself must not pull the carrot back.
  progress_ = std::max(progress_, at.progress);
  off_path_ = at.distance > config_.off_path_limit;
  double carrot = progress_ + config_.lookahead;
  // A carrot already within the pass tolerance would make the controller stop there
  // ("arrived") with the robot no nearer the goal: move it on along the path.
  while (carrot < total && (pointAt(path_, carrot) - robot).norm() < config_.pass_tolerance) {
    carrot += config_.lookahead;
  }
  if (clearance_ && config_.sight_clearance > 0.0) {
    const double sighted = sightedCarrot(robot, std::min(carrot, total));
    out.sighted = sighted < std::min(carrot, total);
    if (out.sighted) carrot = sighted;
  }
  out.final = carrot >= total;
  out.waypoint = out.final ? path_.back() : pointAt(path_, carrot);
  out.tolerance = out.final     ? config_.goal_tolerance
                  : out.sighted ? config_.sighted_tolerance
                                : config_.pass_tolerance;
  out.progress = progress_;
  out.remaining = total - progress_;
  out.off_path = at.distance;
  return out;
}

}  // namespace marblebot::planning
