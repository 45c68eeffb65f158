#include "control/control_loop.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace marblebot::control {
namespace {

constexpr double kMicro = 1e-6;

std::int64_t micros(double seconds) {
  return static_cast<std::int64_t>(std::llround(seconds * 1e6));
}

// later - earlier, saturated: utimes come from messages, and a garbage one (INT64_MIN,
// found by fuzz_control_messages) must not overflow (undefined) but read as "very long
// ago" or "far ahead".
std::int64_t elapsed(std::int64_t later, std::int64_t earlier) {
  std::int64_t d = 0;
  if (!__builtin_sub_overflow(later, earlier, &d)) return d;
  return later > earlier ? std::numeric_limits<std::int64_t>::max()
                         : std::numeric_limits<std::int64_t>::min();
}

}  // namespace

const char* modeName(Mode mode) {
  switch (mode) {
    case Mode::kDriving:
      return "driving";
    case Mode::kArrived:
      return "arrived";
    case Mode::kNoGoal:
      return "no goal";
    case Mode::kStaleGoal:
      return "stale goal";
    case Mode::kNoPose:
      return "no pose";
    case Mode::kScanTimeout:
      return "no scan (deadman)";
  }
  return "?";
}

ControlLoop::ControlLoop(FuzzyController& controller, LoopConfig config)
    : controller_(controller), config_(config) {}

std::optional<Pose2D> ControlLoop::poseAt(std::int64_t utime) const {
  if (!pose_) return std::nullopt;
  const double dt = static_cast<double>(elapsed(utime, pose_->utime)) * kMicro;
  // A pose as far ahead of the scan as the oldest one allowed is behind it is no better:
  // the two do not belong together (a garbage utime, or a scan long delayed).
  if (dt > config_.pose_max_age || dt < -config_.pose_max_age) return std::nullopt;
  if (dt <= 0.0) return pose_->pose;
  // Constant-twist prediction across the (usually one-tick) gap between pose and scan.
  Pose2D p = pose_->pose;
  const double mid = p.theta + 0.5 * pose_->omega * dt;
  p.x += pose_->v * dt * std::cos(mid);
  p.y += pose_->v * dt * std::sin(mid);
  p.theta = wrapAngle(p.theta + pose_->omega * dt);
  return p;
}

DriveOutput ControlLoop::onScan(const Scan& scan) {
  last_scan_utime_ = scan.utime;
  last_scan_tick_ = scan.tick;
  last_deadman_utime_.reset();

  DriveOutput out;
  out.utime = scan.utime;
  out.tick = scan.tick;
  if (!goal_ || goal_->kind == GoalKind::kNone) {
    out.mode = Mode::kNoGoal;
    return out;
  }
  if (elapsed(scan.utime, goal_->utime) > micros(config_.goal_max_age)) {
    out.mode = Mode::kStaleGoal;
    return out;
  }
  const auto pose = poseAt(scan.utime);
  if (!pose) {
    out.mode = Mode::kNoPose;
    return out;
  }
  out.step = controller_.step(scan, *pose, *goal_);
  out.drive = out.step->drive;
  out.mode = out.step->arrived ? Mode::kArrived : Mode::kDriving;
  return out;
}

std::optional<DriveOutput> ControlLoop::onPose(const TimedPose& pose) {
  pose_ = pose;
  if (!first_pose_utime_) first_pose_utime_ = pose.utime;
  const std::int64_t since = last_scan_utime_ ? *last_scan_utime_ : *first_pose_utime_;
  if (elapsed(pose.utime, since) <= micros(config_.scan_timeout)) return std::nullopt;
  if (last_deadman_utime_ &&
      elapsed(pose.utime, *last_deadman_utime_) < micros(config_.deadman_repeat)) {
    return std::nullopt;
  }
  last_deadman_utime_ = pose.utime;
  DriveOutput out;
  out.utime = pose.utime;
  out.tick = last_scan_tick_;
  out.mode = Mode::kScanTimeout;
  return out;
}

std::optional<DriveOutput> ControlLoop::offerScan(const Scan& scan) {
  if (!config_.wait_for_goal || goal_tick_ >= scan.tick) return onScan(scan);
  held_scan_ = scan;
  return std::nullopt;
}

std::optional<DriveOutput> ControlLoop::offerGoal(const Goal& goal, std::int64_t tick) {
  onGoal(goal);
  goal_tick_ = std::max(goal_tick_, tick);
  if (!held_scan_ || goal_tick_ < held_scan_->tick) return std::nullopt;
  const Scan scan = std::move(*held_scan_);
  held_scan_.reset();
  return onScan(scan);
}

}  // namespace marblebot::control
