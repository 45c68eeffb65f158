// The controller's timing rules, on simulation time from the messages only:
// - every SCAN is answered with one DRIVE tagged with its tick and utime;
// - the answer is a stop when there is no GOAL (or KIND_NONE), when the GOAL is older than
//   goal_max_age at the scan's time, or when no pose is known;
// - the deadman: when poses keep coming but no SCAN arrived for scan_timeout of
//   simulation time, a stop is sent (tagged with the last scan's tick).
// Plain C++ so it is tested without LCM; the node only moves messages in and out.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "control/controller.h"

namespace marblebot::control {

struct LoopConfig {
  double goal_max_age = 1.0;    // s of simulation time
  double scan_timeout = 0.5;    // s of simulation time without a SCAN ⇒ stop
  double pose_max_age = 0.5;    // s; an older pose is not used
  double deadman_repeat = 0.1;  // s; while the deadman holds, a stop this often
  // Lockstep with a planner (DESIGN.md): SCAN k is answered only once GOAL k is in.
  bool wait_for_goal = false;
};

enum class Mode { kDriving, kArrived, kNoGoal, kStaleGoal, kNoPose, kScanTimeout };
const char* modeName(Mode mode);

struct DriveOutput {
  std::int64_t utime = 0;  // the answered scan's utime (deadman: the pose's utime)
  std::int64_t tick = -1;  // the answered scan's tick (deadman: the last scan's)
  DriveCommand drive;
  Mode mode = Mode::kNoGoal;
  std::optional<ControlStep> step;  // when the engine ran
};

struct TimedPose {
  std::int64_t utime = 0;
  Pose2D pose;
  double v = 0.0;      // m/s, robot frame, for bridging the gap to the scan's time
  double omega = 0.0;  // rad/s
};

class ControlLoop {
 public:
  ControlLoop(FuzzyController& controller, LoopConfig config);

  void onGoal(const Goal& goal) { goal_ = goal; }
  // Always an answer for the scan.
  DriveOutput onScan(const Scan& scan);
  // A stop when the deadman trips (and again every deadman_repeat while it holds).
  std::optional<DriveOutput> onPose(const TimedPose& pose);

  // The lockstep pairing. Without wait_for_goal, offerScan answers at once (onScan) and
  // offerGoal only stores the goal. With it, the scan is held until the GOAL of its tick
  // (or a later one) is in; a newer scan replaces a held one (the sim moved on).
  std::optional<DriveOutput> offerScan(const Scan& scan);
  std::optional<DriveOutput> offerGoal(const Goal& goal, std::int64_t tick);

  const std::optional<Goal>& goal() const { return goal_; }
  // The tick of the scan held for its GOAL (wait_for_goal), if any.
  std::optional<std::int64_t> heldScanTick() const {
    return held_scan_ ? std::optional<std::int64_t>(held_scan_->tick) : std::nullopt;
  }

 private:
  // The pose at `utime`, advanced along its own velocities if it is a little older.
  std::optional<Pose2D> poseAt(std::int64_t utime) const;

  FuzzyController& controller_;
  LoopConfig config_;
  std::optional<Goal> goal_;
  std::optional<TimedPose> pose_;
  std::optional<std::int64_t> last_scan_utime_;
  std::int64_t last_scan_tick_ = -1;
  std::optional<std::int64_t> first_pose_utime_;
  std::optional<std::int64_t> last_deadman_utime_;
  std::optional<Scan> held_scan_;
  std::int64_t goal_tick_ = -1;
};

}  // namespace marblebot::control
