// The planner node's inputs -> the Mission's: MARBLES as sightings, MARBLE_EVENT as a
// collection, ROOM_PLAN's rooms (SIM_STATUS: common/sim_status_message.h). Bad input comes
// back as a problem for the node to count and drop (never a throw): a message the node and
// the fuzz target judge the same way.
#pragma once

#include <marblebot/marble_event_t.hpp>
#include <marblebot/marble_list_t.hpp>
#include <marblebot/room_plan_t.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/geometry.h"
#include "planning/mission.h"

namespace marblebot::planning {

struct Sightings {
  std::vector<MarbleSighting> marbles;  // those with a finite position
  std::vector<int> not_finite;          // ids of those left out
};

// nullopt when nmarbles does not match the list. A marble is confirmed when fusion has
// seen it with both sensors (source FUSED; docs/perception.md, Fusion).
std::optional<Sightings> sightingsFromMessage(const marble_list_t& msg);

// Where a marble was collected; nullopt for an event that is not a collection. *bad is set
// when the position is not finite (the event is then unusable).
std::optional<Vec2> collectedAt(const marble_event_t& msg, bool* bad);

// The room order; nullopt when nrooms does not match the list.
std::optional<std::vector<int>> roomsFromMessage(const room_plan_t& msg);

}  // namespace marblebot::planning
