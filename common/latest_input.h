// Realtime mode (issue 12): a node that is slower than its inputs acts on the newest one
// and counts the ones it passes over. The node drains LCM's queue into a LatestInput, then
// acts on take(); every offer that replaced a waiting input is one skipped ("superseded").
#pragma once

#include <optional>
#include <utility>

namespace marblebot {

template <class T>
class LatestInput {
 public:
  // Keeps `value` as the newest input; true when it replaced one not yet taken.
  bool offer(T value) {
    const bool replaced = value_.has_value();
    value_ = std::move(value);
    return replaced;
  }
  // The newest input, once.
  std::optional<T> take() {
    std::optional<T> out = std::move(value_);
    value_.reset();
    return out;
  }
  bool waiting() const { return value_.has_value(); }

 private:
  std::optional<T> value_;
};

}  // namespace marblebot
