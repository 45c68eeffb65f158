// libFuzzer: marblebot-planner's handlers (planning/planner_main.cc) on a sequence of
// messages on POSE_TRUTH, MARBLES, MARBLE_EVENT, ROOM_PLAN, SCAN and SIM_STATUS, over
// smallworld: the node's decode (decodeMessage), its checks (poseFromMessage,
// mission_messages.h) and the Mission on what passes (a ROOM_PLAN of any rooms, marbles
// anywhere, collections, the simulator's counts, steps at any pose), as the node runs it
// outside lockstep.
#include <marblebot/laser_scan_t.hpp>
#include <marblebot/marble_event_t.hpp>
#include <marblebot/marble_list_t.hpp>
#include <marblebot/pose2d_t.hpp>
#include <marblebot/room_plan_t.hpp>
#include <marblebot/sim_status_t.hpp>
#include <memory>

#include "common/lcm_node.h"
#include "common/pose_message.h"
#include "common/sim_status_message.h"
#include "common/world.h"
#include "planning/mission.h"
#include "planning/mission_messages.h"
#include "planning/path_planner.h"
#include "planning/room_graph.h"
#include "test/fuzz/fuzz_support.h"

namespace mb = marblebot;
namespace pl = marblebot::planning;

namespace {

struct Setting {
  mb::World world;
  pl::RoomGraph rooms;
  std::unique_ptr<pl::PathPlanner> planner;
};

const Setting& setting() {
  static const Setting s = [] {
    Setting out{
        mb::loadWorld(std::string(MARBLEBOT_SOURCE_DIR) + "/worlds/smallworld.yaml"), {}, {}};
    out.rooms = pl::buildRoomGraph(out.world, pl::RoomGraphOptions{});
    out.planner = pl::makePathPlanner(out.world.grid, pl::PlannerConfig{});
    return out;
  }();
  return s;
}

void handle(pl::Mission& mission, int channel, const std::vector<std::uint8_t>& bytes) {
  switch (channel) {
    case 0: {
      mb::pose2d_t m;
      if (!mb::decodeMessage(bytes.data(), bytes.size(), m)) return;
      const auto pose = mb::poseFromMessage(m);
      if (!pose) return;
      (void)mission.step(m.utime, *pose);
      return;
    }
    case 1: {
      mb::marble_list_t m;
      if (!mb::decodeMessage(bytes.data(), bytes.size(), m)) return;
      const auto sightings = pl::sightingsFromMessage(m);
      if (sightings) mission.onMarbles(m.utime, sightings->marbles);
      return;
    }
    case 2: {
      mb::marble_event_t m;
      if (!mb::decodeMessage(bytes.data(), bytes.size(), m)) return;
      bool bad = false;
      const auto where = pl::collectedAt(m, &bad);
      if (!where) return;
      mission.onCollected(*where, m.remaining);
      (void)mission.takeLog();
      return;
    }
    case 3: {
      mb::room_plan_t m;
      if (!mb::decodeMessage(bytes.data(), bytes.size(), m)) return;
      const auto rooms = pl::roomsFromMessage(m);
      if (rooms) mission.setRoomPlan(*rooms, m.policy);
      return;
    }
    case 4: {
      mb::laser_scan_t m;  // only checked by the node
      (void)mb::decodeMessage(bytes.data(), bytes.size(), m);
      return;
    }
    default: {
      mb::sim_status_t m;
      if (!mb::decodeMessage(bytes.data(), bytes.size(), m)) return;
      const auto count = mb::simCountFromMessage(m);
      if (count) mission.onSimCount(count->collected, count->remaining);
      (void)mission.takeLog();
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Setting& s = setting();
  // A copy of one mission made once: building one (viewpoints, coverage) is the slow part.
  static const pl::Mission fresh(s.rooms, *s.planner, pl::MissionConfig{});
  pl::Mission mission(fresh);
  mb::fuzz::forEachMessage(data, size, 6, [&](int channel, const std::vector<std::uint8_t>& bytes) {
    handle(mission, channel, bytes);
  });
  return 0;
}
