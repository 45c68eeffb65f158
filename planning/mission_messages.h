// The planner node's inputs -> the Mission's: MARBLES as sightings, MARBLE_EVENT as a
// collection, SIM_STATUS as the simulator's count, ROOM_PLAN's rooms. Bad input comes back as a
// problem for the node to count and drop (never a throw): a message the node and the fuzz target
// judge the same way.
#pragma once

#include <marblebot/marble_event_t.hpp>
#include <marblebot/marble_list_t.hpp>
#include <marblebot/room_plan_t.hpp>
#include <marblebot/sim_status_t.hpp>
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

struct SimCount {
  int collected = 0;
  int remaining = 0;
};

// The simulator's count of marbles; nullopt unless 0 <= marbles_remaining <= marbles_total.
std::optional<SimCount> simCountFromMessage(const sim_status_t& msg);

// The room order; nullopt when nrooms does not match the list.
std::optional<std::vector<int>> roomsFromMessage(const room_plan_t& msg);

}  // namespace marblebot::planning
