// lcm_probe publish|subscribe|ping: a real publisher and subscriber process pair over UDP
// multicast; ping publishes one PROBE_PING (a HEARTBEAT) and exits, for a script that waits
// until a recorder has seen a message. The subscriber checks every decoded field, answers with an
// ACK once it has `count` good messages, and exits 0; the publisher sends until it hears the ACK.
// The ACK handshake is the synchronisation: nobody sleeps waiting for the other to start.
#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <marblebot/heartbeat_t.hpp>
#include <marblebot/laser_scan_t.hpp>

#include "common/cli.h"
#include "common/lcm_node.h"
#include "sim/lidar_config.h"
#include "test/support/messages.h"

namespace {

using marblebot::laser_scan_t;

// A pattern that changes with the tick, so that every field check means something.
laser_scan_t makeScan(int64_t tick) {
  std::vector<float> ranges;
  for (int i = 0; i < marblebot::sim::LidarConfig{}.beams; ++i)
    ranges.push_back(0.5f + 0.01f * static_cast<float>((i + tick) % 100));
  return marblebot::test::scanMessage(tick, std::move(ranges));
}

bool matches(const laser_scan_t& got) {
  const laser_scan_t want = makeScan(got.tick);
  return got.utime == want.utime && got.nranges == want.nranges && got.ranges == want.ranges &&
         got.angle_min == want.angle_min && got.range_max == want.range_max;
}

int publish(marblebot::LcmNode& node, int max_messages) {
  bool acked = false;
  node.subscribe<marblebot::heartbeat_t>("PROBE_ACK", [&](const auto&) { acked = true; });
  for (int64_t tick = 0; tick < max_messages && !acked; ++tick) {
    node.publish("PROBE_SCAN", makeScan(tick));
    node.spinOnce(10);  // waits for the ACK, at most 10 ms per message
  }
  std::cout << "lcm_probe publish: " << (acked ? "acknowledged" : "no ACK") << '\n';
  return acked ? 0 : 1;
}

int subscribe(marblebot::LcmNode& node, int count) {
  int good = 0, bad = 0;
  node.subscribe<laser_scan_t>("PROBE_SCAN",
                               [&](const laser_scan_t& scan) { (matches(scan) ? good : bad)++; });
  while (good < count && node.spinOnce(100)) {
  }
  marblebot::heartbeat_t ack{};
  ack.node = "lcm_probe";
  ack.messages_in = good;
  // The publisher may miss one ACK in flight; a few copies cost nothing.
  for (int i = 0; i < 5; ++i) node.publish("PROBE_ACK", ack);
  std::cout << "lcm_probe subscribe: " << good << " good, " << bad << " bad, "
            << node.counters().decode_errors << " undecodable\n";
  return good >= count && bad == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"LCM publisher/subscriber probe for the multi-process tests."};
  std::string role, url;
  int count = 20;
  app.add_option("role", role, "publish, subscribe or ping")
      ->required()
      ->check(CLI::IsMember({"publish", "subscribe", "ping"}));
  app.add_option("--count", count, "messages the subscriber needs");
  marblebot::addLcmUrlOption(app, url);
  return marblebot::runMain("lcm_probe", app, argc, argv, [&] {
    marblebot::LcmNode node("lcm_probe_" + role, marblebot::resolveLcmUrl(url));
    if (role == "ping") {
      marblebot::heartbeat_t ping{};
      ping.node = "lcm_probe";
      node.publish("PROBE_PING", ping);
      return 0;
    }
    return role == "publish" ? publish(node, 100 * count) : subscribe(node, count);
  });
}
