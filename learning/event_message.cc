#include "learning/event_message.h"

#include <cmath>

namespace marblebot::learning {

std::optional<MarbleEvent> eventFromMessage(const marble_event_t& msg) {
  if (msg.id < 0 || msg.total < 0 || msg.remaining < 0 || !std::isfinite(msg.x) ||
      !std::isfinite(msg.y)) {
    return std::nullopt;
  }
  return MarbleEvent{msg.utime,          msg.id,        msg.x,    msg.y, msg.room,
                     msg.collected != 0, msg.remaining, msg.total};
}

}  // namespace marblebot::learning
