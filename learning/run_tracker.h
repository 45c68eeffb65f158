// One run's finds, from MARBLE_EVENT: each marble counted once (by id), in the room the
// event names (or, when it names none, the room at its position), with its time.
#pragma once

#include <cstdint>
#include <functional>
#include <set>
#include <string>

#include "learning/find_store.h"

namespace marblebot::learning {

struct MarbleEvent {
  std::int64_t utime = 0;
  int id = 0;
  double x = 0.0, y = 0.0;
  int room = 0;
  bool collected = false;
  int remaining = 0;
  int total = 0;
};

class RunTracker {
 public:
  // roomAt(x, y) -> label (0: none) for events that name no room.
  explicit RunTracker(std::function<int(double, double)> room_at) : room_at_(std::move(room_at)) {}

  // Returns false (and counts nothing) for an event that is not a new collection.
  bool offer(const MarbleEvent& event);
  void setPlan(const std::string& policy, const std::vector<int>& order);
  void setSimTime(double seconds) { run_.sim_time = std::max(run_.sim_time, seconds); }
  const RunRecord& record() const { return run_; }
  int unplaced() const { return unplaced_; }  // collections in no room

 private:
  std::function<int(double, double)> room_at_;
  std::set<int> seen_;
  RunRecord run_;
  int unplaced_ = 0;
};

}  // namespace marblebot::learning
