#include "learning/run_tracker.h"

#include <cmath>

namespace marblebot::learning {

bool RunTracker::offer(const MarbleEvent& event) {
  // A count the store cannot hold would make the saved store corrupt, refused at the next
  // start (found by fuzz_learner_messages: total = 2^31 - 1): such an event is garbage.
  if (event.total > kStoreMaxCount || event.remaining > kStoreMaxCount) return false;
  if (event.total > 0) run_.total = event.total;
  if (!event.collected || !seen_.insert(event.id).second) return false;
  const double t = event.utime * 1e-6;
  int room = event.room;
  if (room <= 0 && std::isfinite(event.x) && std::isfinite(event.y))
    room = room_at_(event.x, event.y);
  if (room > 0) {
    ++run_.finds[room];
  } else {
    ++unplaced_;
  }
  ++run_.collected;
  run_.times.push_back(t);
  setSimTime(t);
  return true;
}

void RunTracker::setPlan(const std::string& policy, const std::vector<int>& order) {
  run_.policy = policy;
  run_.order = order;
}

}  // namespace marblebot::learning
