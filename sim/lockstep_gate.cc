#include "sim/lockstep_gate.h"

#include <algorithm>

namespace marblebot::sim {

void LockstepGate::expect(std::int64_t tick) {
  if (tick != tick_) answer_.reset();
  tick_ = tick;
}

bool LockstepGate::offer(std::int64_t tick, const DriveCommand& command) {
  if (tick_ < 0 || tick != tick_) return false;
  answer_ = command;
  return true;
}

void LockstepGate::clear() {
  tick_ = -1;
  answer_.reset();
}

DriveCommand LockstepGate::take() {
  const DriveCommand command = answer_.value_or(DriveCommand{});
  answer_.reset();
  return command;
}

bool LockstepGate::expired(Clock::time_point now) const {
  return std::chrono::duration<double>(now - wait_start_).count() >= timeout_;
}

int LockstepGate::waitMs(Clock::time_point now, int slice_ms) const {
  const double left = timeout_ - std::chrono::duration<double>(now - wait_start_).count();
  return std::clamp(static_cast<int>(left * 1000.0), 1, std::max(1, slice_ms));
}

}  // namespace marblebot::sim
