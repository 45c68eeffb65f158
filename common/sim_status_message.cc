#include "common/sim_status_message.h"

namespace marblebot {

std::optional<SimCount> simCountFromMessage(const sim_status_t& msg) {
  if (msg.marbles_remaining < 0 || msg.marbles_remaining > msg.marbles_total) return std::nullopt;
  return SimCount{msg.marbles_total - msg.marbles_remaining, msg.marbles_remaining};
}

}  // namespace marblebot
