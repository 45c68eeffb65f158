#include "planning/mission_messages.h"

#include <cmath>

namespace marblebot::planning {

std::optional<Sightings> sightingsFromMessage(const marble_list_t& msg) {
  if (msg.nmarbles != static_cast<int>(msg.marbles.size())) return std::nullopt;
  Sightings out;
  for (const marble_t& m : msg.marbles) {
    if (!std::isfinite(m.x) || !std::isfinite(m.y)) {
      out.not_finite.push_back(m.id);
      continue;
    }
    out.marbles.push_back({m.id, Vec2(m.x, m.y), m.source == marble_t::SOURCE_FUSED});
  }
  return out;
}

std::optional<Vec2> collectedAt(const marble_event_t& msg, bool* bad) {
  *bad = !std::isfinite(msg.x) || !std::isfinite(msg.y);
  if (*bad || !msg.collected) return std::nullopt;
  return Vec2(msg.x, msg.y);
}

std::optional<std::vector<int>> roomsFromMessage(const room_plan_t& msg) {
  if (msg.nrooms != static_cast<int>(msg.rooms.size())) return std::nullopt;
  return std::vector<int>(msg.rooms.begin(), msg.rooms.end());
}

}  // namespace marblebot::planning
