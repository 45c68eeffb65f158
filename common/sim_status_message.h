// sim_status_t -> the simulator's count of marbles, for the nodes that check their own
// count against it (the planner and the learner catch up or notice a lost MARBLE_EVENT):
// nullopt unless 0 <= marbles_remaining <= marbles_total, which each node counts and drops.
#pragma once

#include <marblebot/sim_status_t.hpp>
#include <optional>

namespace marblebot {

struct SimCount {
  int collected = 0;
  int remaining = 0;
};

std::optional<SimCount> simCountFromMessage(const sim_status_t& msg);

}  // namespace marblebot
