// lcm_large_filter: the kernel-side filter of LcmNode (common/lcm_datagram_filter.h) on
// the real udpm bus of netns-run, with four LcmNodes in one process:
//  - "filtered" subscribes PROBE_DATA, Q and ABCD (names of every length class the filter
//    compares: words, a half word, a byte): it gets every message on them that fits in one
//    datagram, no fragmented one, and its socket counts the datagrams dropped;
//  - "camera" also subscribes CAMERA: it gets the fragmented message too;
//  - "open" subscribes a regex: no filter, nothing dropped, it gets everything.
// Each round sends a big message (200 KB, four datagrams), one of 60 KB (one datagram:
// liblcm fragments beyond 65,499 bytes), one on a channel nobody names (PROBE_DATB), one
// on Q and ABCD, and last a small one on PROBE_DATA, all from one socket. A receiver's
// socket keeps that order, so once it has the last one, the others came before it or never
// will: no sleeping.
#include <cstdint>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "common/cli.h"
#include "common/lcm_node.h"

namespace {

using marblebot::LcmNode;
using Seen = std::map<std::string, int>;  // "channel/kind" -> messages handled

void count(LcmNode& node, const std::string& channel, Seen* seen) {
  node.subscribeRaw(channel, [seen](const lcm::ReceiveBuffer* b) {
    const auto* bytes = static_cast<const std::uint8_t*>(b->data);
    if (b->data_size > 0) ++(*seen)[std::string(1, static_cast<char>(bytes[0]))];
  });
}

// Spins `node` until it has handled `last` 'S' messages (false after 100 idle waits).
bool until(LcmNode& node, Seen& seen, int last) {
  for (int idle = 0; seen["S"] < last && idle < 100;) {
    if (!node.spinOnce(100)) return false;
    if (seen["S"] < last) ++idle;
  }
  return seen["S"] >= last;
}

void send(LcmNode& node, const std::string& channel, char kind, std::size_t size) {
  std::vector<std::uint8_t> data(size, 0);
  data[0] = static_cast<std::uint8_t>(kind);
  node.lcm().publish(channel, data.data(), static_cast<unsigned>(data.size()));
}

bool check(bool ok, const std::string& what) {
  if (!ok) std::cout << "lcm_large_filter: FAIL: " << what << '\n';
  return ok;
}

}  // namespace

int main() {
  const std::string url = marblebot::resolveLcmUrl("");
  LcmNode filtered("lcm_large_filter_filtered", url);
  LcmNode camera("lcm_large_filter_camera", url);
  LcmNode open("lcm_large_filter_open", url);
  LcmNode sender("lcm_large_filter_sender", url);
  Seen at_filtered, at_camera, at_open;
  for (const char* channel : {"PROBE_DATA", "Q", "ABCD"}) count(filtered, channel, &at_filtered);
  count(camera, "PROBE_DATA", &at_camera);
  count(camera, "CAMERA", &at_camera);
  count(open, "PROBE_DAT.", &at_open);
  bool ok = check(filtered.dropsLargeMessages(), "no filter of fragments on the PROBE_DATA node");
  ok = check(camera.filtersChannels() && !camera.dropsLargeMessages(),
             "the CAMERA node: want a channel filter that keeps fragments") &&
       ok;
  ok = check(!open.filtersChannels(), "a filter on the node with a regex") && ok;
  const long drops_before = filtered.kernelDrops();
  const int rounds = 3;
  for (int round = 1; ok && round <= rounds; ++round) {
    send(sender, "PROBE_DATA", 'B', 200000);
    send(sender, "PROBE_DATA", 'F', 60000);
    send(sender, "PROBE_DATB", 'X', 100);
    send(sender, "Q", 'q', 10);
    send(sender, "ABCD", 'a', 10);
    send(sender, "PROBE_DATA", 'S', 100);
    ok = check(until(filtered, at_filtered, round) && until(camera, at_camera, round) &&
                   until(open, at_open, round),
               "round " + std::to_string(round) + ": the last message did not arrive");
  }
  const long dropped = filtered.kernelDrops() - drops_before;
  std::cout << "lcm_large_filter: filtered node got B " << at_filtered["B"] << ", F "
            << at_filtered["F"] << ", q " << at_filtered["q"] << ", a " << at_filtered["a"]
            << ", S " << at_filtered["S"] << ", its socket dropped " << dropped
            << " datagrams; camera node B " << at_camera["B"] << ", F " << at_camera["F"]
            << "; regex node B " << at_open["B"] << ", X " << at_open["X"] << ", dropped "
            << open.kernelDrops() << '\n';
  ok = check(at_filtered["B"] == 0 && at_filtered["F"] == rounds && at_filtered["S"] == rounds &&
                 at_filtered["q"] == rounds && at_filtered["a"] == rounds,
             "the filtered node: want no B and every F, S, q, a") &&
       ok;
  // Four fragments and one PROBE_DATB a round at least (HEARTBEATs of the others too).
  ok = check(dropped >= 5 * rounds, "the filtered node's socket dropped too few") && ok;
  ok = check(at_camera["B"] == rounds && at_camera["F"] == rounds,
             "the CAMERA node: want every B, F") &&
       ok;
  ok = check(at_open["B"] == rounds && at_open["X"] == rounds && open.kernelDrops() == 0,
             "the regex node: want everything, nothing dropped") &&
       ok;
  std::cout << "lcm_large_filter: " << (ok ? "ok" : "FAIL") << '\n';
  return ok ? 0 : 1;
}
