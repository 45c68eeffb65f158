// Rate-limited logging of a repeated event (a dropped message, a timeout, a rejected
// command): the first few occurrences are worth a line each, then only every n-th (or
// none), so a flood of bad input cannot flood the log while the count still tells the
// story (HEARTBEAT, the summary). Counts occurrences, not wall time: deterministic.
#pragma once

#include <cstdint>

#include "common/log.h"

namespace marblebot {

class LogLimit {
 public:
  // Logs occurrences 1..first, then every `every`-th after that (0: none after `first`).
  explicit LogLimit(std::int64_t first = 3, std::int64_t every = 0)
      : first_(first), every_(every) {}

  // Counts one occurrence; true when this one should be logged.
  bool count() {
    ++count_;
    if (count_ <= first_) return true;
    return every_ > 0 && (count_ - first_) % every_ == 0;
  }
  // Occurrences counted so far.
  std::int64_t total() const { return count_; }

  // Counts one occurrence and logs `args` at `level` (with the running count) when due.
  template <class... Args>
  void log(LogLevel level, const Args&... args) {
    if (count()) logAt(level, args..., " (", count_, " so far)");
  }
  template <class... Args>
  void warn(const Args&... args) {
    log(LogLevel::kWarn, args...);
  }

 private:
  std::int64_t first_;
  std::int64_t every_;
  std::int64_t count_ = 0;
};

}  // namespace marblebot
