// MARBLE_EVENT -> the RunTracker's MarbleEvent, for marblebot-learner and its fuzz target:
// nullopt when an id or count is negative or the position is not finite.
#pragma once

#include <marblebot/marble_event_t.hpp>
#include <optional>

#include "learning/run_tracker.h"

namespace marblebot::learning {

std::optional<MarbleEvent> eventFromMessage(const marble_event_t& msg);

}  // namespace marblebot::learning
