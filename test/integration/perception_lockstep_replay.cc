// perception_lockstep_replay LOG --out FILE: replays a recorded run's sensor channels
// (SCAN, CAMERA, ODOM, POSE_TRUTH, MARBLE_EVENT, in the log's order) into a running
// marblebot-perception, tick by tick: after POSE_TRUTH k (the tick's last message) it waits
// for perception's MARBLES k before sending tick k + 1, so nothing is lost and nothing
// depends on scheduling. Writes one line per perception output (LINES, MARBLES_LIDAR,
// MARBLES_CAMERA, MARBLES, MAP: channel and a hash of its bytes) in arrival order, up to
// the answer to the last tick but one (the last tick's MAP may still be on its way). Two
// replays of one log must write identical files. Exit 1 when perception does not answer.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <lcm/lcm-cpp.hpp>
#include <marblebot/heartbeat_t.hpp>
#include <marblebot/marble_list_t.hpp>
#include <marblebot/pose2d_t.hpp>
#include <set>
#include <string>
#include <vector>

#include "common/cli.h"
#include "common/lcm_node.h"
#include "test/support/fnv1a.h"

namespace {

using namespace marblebot;

using marblebot::test::fnv1a;

struct Event {
  std::string channel;
  std::vector<std::uint8_t> data;
  std::int64_t tick = -1;  // POSE_TRUTH's, the tick's last message; else -1
};

std::vector<Event> readSensors(const std::string& path) {
  static const std::set<std::string> kSensors = {"SCAN", "CAMERA", "ODOM", "POSE_TRUTH",
                                                 "MARBLE_EVENT"};
  lcm::LogFile log(path, "r");
  if (!log.good()) throw std::runtime_error(path + ": cannot open the LCM log");
  std::vector<Event> events;
  while (const lcm::LogEvent* e = log.readNextEvent()) {
    if (kSensors.count(e->channel) == 0) continue;
    const auto* bytes = static_cast<const std::uint8_t*>(e->data);
    Event ev{e->channel, std::vector<std::uint8_t>(bytes, bytes + e->datalen)};
    if (e->channel == "POSE_TRUTH") {
      pose2d_t p{};
      if (p.decode(e->data, 0, e->datalen) < 0) throw std::runtime_error(path + ": bad POSE_TRUTH");
      ev.tick = p.tick;
    }
    events.push_back(std::move(ev));
  }
  return events;
}

int replay(const std::string& log_path, const std::string& out_path, double timeout) {
  const std::vector<Event> events = readSensors(log_path);
  std::int64_t last_tick = -1;
  for (const Event& e : events) last_tick = std::max(last_tick, e.tick);
  if (last_tick < 1) throw std::runtime_error(log_path + ": fewer than two ticks");
  LcmNode node("perception-replay", resolveLcmUrl(""));
  std::vector<std::string> lines;
  bool recording = true, perception_up = false;
  std::int64_t answered = -1;
  for (const char* channel : {"LINES", "MARBLES_LIDAR", "MARBLES_CAMERA", "MARBLES", "MAP"}) {
    node.subscribeRaw(channel, [&, name = std::string(channel)](const lcm::ReceiveBuffer* b) {
      if (!recording) return;
      char line[96];
      std::snprintf(line, sizeof line, "%s %016llx", name.c_str(),
                    static_cast<unsigned long long>(fnv1a(b->data, b->data_size)));
      lines.emplace_back(line);
      if (name != "MARBLES") return;
      marble_list_t m;
      if (m.decode(b->data, 0, b->data_size) < 0) return;
      answered = m.tick;
      if (answered >= last_tick) recording = false;  // stop at the last tick's answer...
      if (answered >= last_tick) lines.pop_back();   // ...which is left out with its MAP
    });
  }
  node.subscribeRaw("HEARTBEAT", [&](const lcm::ReceiveBuffer* b) {
    heartbeat_t beat;
    if (beat.decode(b->data, 0, b->data_size) >= 0 && beat.node == "marblebot-perception") {
      perception_up = true;
    }
  });
  using Clock = std::chrono::steady_clock;
  const auto waitFor = [&](auto&& done, const std::string& what) {
    const auto start = Clock::now();
    while (!done()) {
      if (std::chrono::duration<double>(Clock::now() - start).count() > timeout) {
        throw std::runtime_error("no " + what + " within " + std::to_string(timeout) + " s");
      }
      node.lcm().handleTimeout(50);
    }
  };
  waitFor([&] { return perception_up; }, "HEARTBEAT from marblebot-perception");
  for (const Event& e : events) {
    node.lcm().publish(e.channel, e.data.data(), static_cast<unsigned int>(e.data.size()));
    if (e.tick < 0) continue;
    waitFor([&] { return answered >= e.tick; }, "MARBLES for tick " + std::to_string(e.tick));
  }
  std::ofstream out(out_path);
  for (const auto& line : lines) out << line << '\n';
  std::fprintf(stderr, "perception_lockstep_replay: %lld ticks, %zu outputs to %s\n",
               static_cast<long long>(last_tick + 1), lines.size(), out_path.c_str());
  return lines.empty() ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Replays a log's sensor channels into marblebot-perception in lockstep."};
  std::string log, out;
  double timeout = 20;
  app.add_option("log", log)->required();
  app.add_option("--out", out, "where the outputs' hashes go")->required();
  app.add_option("--timeout", timeout, "wall seconds to wait for one answer");
  return runMain("perception_lockstep_replay", app, argc, argv,
                 [&] { return replay(log, out, timeout); });
}
