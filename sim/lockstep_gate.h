// The simulator's side of lockstep (DESIGN.md "Time, ticks and lockstep"): once tick k's
// sensor messages are out, only the DRIVE tagged k may move the robot to k + 1. Answers
// to other ticks are stale and ignored. With no answer within the timeout (wall time: a
// peer that died must not hang the run) the sim steps on holding the last command, and
// the first timeout and every 50th after it are worth a log line.
// Plain C++, no LCM: the node feeds it DRIVEs and the wall clock, so it is tested alone.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>

#include "common/log_limit.h"
#include "sim/drive.h"

namespace marblebot::sim {

class LockstepGate {
 public:
  using Clock = std::chrono::steady_clock;

  explicit LockstepGate(double timeout_seconds) : timeout_(timeout_seconds) {}

  // Tick `tick`'s messages are published: from now on only its DRIVE counts.
  void expect(std::int64_t tick);
  // A DRIVE tagged `tick`: kept (returns true) only when it answers the expected tick; a
  // second answer to the same tick replaces the first.
  bool offer(std::int64_t tick, const DriveCommand& command);
  // Forgets the expected tick and any answer (a reset restarts at tick 0).
  void clear();

  // The wait for the expected tick's answer starts (again) at `now`.
  void startWaiting(Clock::time_point now) { wait_start_ = now; }
  bool answered() const { return answer_.has_value(); }
  // The answer, once; the gate is then empty until the next tick's DRIVE.
  DriveCommand take();
  // Whether the wait begun by startWaiting has used up the timeout.
  bool expired(Clock::time_point now) const;
  // How long the caller may block for messages before looking again: the time left, at
  // most `slice_ms` and at least 1 ms.
  int waitMs(Clock::time_point now, int slice_ms = 100) const;

  // Counts a timeout; true when it should be logged (the first, then every 50th).
  bool noteTimeout() { return timeout_log_.count(); }
  std::int64_t timeouts() const { return timeout_log_.total(); }
  double timeoutSeconds() const { return timeout_; }
  std::int64_t expectedTick() const { return tick_; }

 private:
  double timeout_;
  std::int64_t tick_ = -1;
  std::optional<DriveCommand> answer_;
  Clock::time_point wait_start_{};
  LogLimit timeout_log_{1, 50};
};

}  // namespace marblebot::sim
