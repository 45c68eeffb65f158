// libFuzzer: marblebot-learner's handlers (learning/learner_node.cc) on a sequence of
// messages on HEARTBEAT, MISSION and MARBLE_EVENT, over smallworld's rooms: the node's
// decode (decodeMessage), its checks (eventFromMessage), the
// RunTracker, and when MISSION says done the run recorded as the node records it: added
// to a store, saved, and loaded back, which must succeed (a store the learner wrote is
// never refused).
#include <marblebot/heartbeat_t.hpp>
#include <marblebot/marble_event_t.hpp>
#include <marblebot/mission_status_t.hpp>

#include "common/lcm_node.h"
#include "common/world.h"
#include "learning/event_message.h"
#include "learning/find_store.h"
#include "learning/run_tracker.h"
#include "planning/room_graph.h"
#include "test/fuzz/fuzz_support.h"

namespace mb = marblebot;
namespace ln = marblebot::learning;

namespace {

const mb::planning::RoomGraph& rooms() {
  static const mb::planning::RoomGraph graph = mb::planning::buildRoomGraph(
      mb::loadWorld(std::string(MARBLEBOT_SOURCE_DIR) + "/worlds/smallworld.yaml"));
  return graph;
}

void record(const ln::RunTracker& tracker) {
  const std::string path = (mb::fuzz::scratchDir() / "finds.json").string();
  ln::FindStore store;
  store.addRun("smallworld", tracker.record());
  store.save(path);
  try {
    const ln::FindStore back = ln::FindStore::load(path);
    if (back.runs("smallworld").size() != 1) throw std::runtime_error("the run is not in it");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz learner: a store the learner saved does not load: %s\n", e.what());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& graph = rooms();
  ln::RunTracker tracker([&graph](double x, double y) { return graph.roomAt(mb::Vec2(x, y)); });
  tracker.setPlan("fuzz", {1, 2});
  bool recorded = false;
  mb::fuzz::forEachMessage(data, size, 3, [&](int channel, const std::vector<std::uint8_t>& bytes) {
    switch (channel) {
      case 0: {
        mb::heartbeat_t m;
        (void)mb::decodeMessage(bytes.data(), bytes.size(), m);  // names and states only
        return;
      }
      case 1: {
        mb::mission_status_t m;
        if (!mb::decodeMessage(bytes.data(), bytes.size(), m)) return;
        tracker.setSimTime(static_cast<double>(m.utime) * 1e-6);
        if ((m.state == "done" || m.state == "failed") && !recorded) {
          recorded = true;
          record(tracker);
        }
        return;
      }
      default: {
        mb::marble_event_t m;
        if (!mb::decodeMessage(bytes.data(), bytes.size(), m)) return;
        const auto event = ln::eventFromMessage(m);
        if (!event || recorded) return;
        (void)tracker.offer(*event);
      }
    }
  });
  return 0;
}
