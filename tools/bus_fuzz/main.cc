// marblebot-bus-fuzz: bad input on every channel while the stack runs (issue 13). Waits
// for a HEARTBEAT from each node of --expect, then sends --rate messages per second for
// --seconds: round robin over DESIGN.md's channels and four kinds of garbage (random
// bytes, truncated, wrong fingerprint, another type; tools/bus_fuzz/garbage.h), none of
// which decodes. Then it waits for each expected node's first HEARTBEAT sent after the
// last message and checks that its decode_errors grew by exactly the number sent on the
// channels it subscribes to. Prints one JSON object; exit 0 when every node counted all
// of them, 1 otherwise (a node silent, or a count off).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>
#include <marblebot/heartbeat_t.hpp>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "common/cli.h"
#include "common/lcm_node.h"
#include "common/log.h"
#include "tools/bus_fuzz/garbage.h"

namespace {

using namespace marblebot;
using namespace marblebot::bus_fuzz;
using Clock = std::chrono::steady_clock;

struct Options {
  std::string url;
  double rate = 1000.0;
  double seconds = 10.0;
  std::uint64_t seed = 1;
  std::vector<std::string> expect;
  double timeout = 60.0;
};

struct Beat {
  heartbeat_t msg;
  Clock::time_point received;
};

class BusFuzz {
 public:
  explicit BusFuzz(const Options& o) : o_(o), node_("marblebot-bus-fuzz", o.url), rng_(o.seed) {
    node_.subscribe<heartbeat_t>("HEARTBEAT", [this](const heartbeat_t& m) {
      beats_[m.node] = {m, Clock::now()};
    });
  }

  int run() {
    const Clock::time_point deadline =
        Clock::now() +
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o_.timeout));
    if (!waitFor([&] { return allBeatenAfter(Clock::time_point{}); }, deadline)) {
      return report(false, "not every expected node sent a HEARTBEAT");
    }
    for (const auto& n : o_.expect) before_[n] = beats_[n].msg.decode_errors;
    send();
    // Every message reached the nodes within microseconds (loopback), but a node busy in
    // a long step (the planner planning for 2 s on bigworld) counts what waits in its
    // queue only after it: wait, up to 10 s, until each node's HEARTBEAT sent after the
    // end counts them all (or says the node is stopping).
    const auto settled = end_ + std::chrono::milliseconds(200);
    const auto patience = std::min(deadline, end_ + std::chrono::seconds(10));
    const bool heard = waitFor([&] { return allBeatenAfter(settled); }, deadline);
    if (heard) waitFor([&] { return allCounted(); }, patience);
    return report(heard, heard ? "" : "a node sent no HEARTBEAT after the fuzzing");
  }

 private:
  template <class Done>
  bool waitFor(Done done, Clock::time_point deadline) {
    while (!done()) {
      if (Clock::now() > deadline || !node_.spinOnce(50)) return false;
    }
    return true;
  }

  // True when each expected node's latest HEARTBEAT came after `t` (or it said stopping:
  // its final count, which the check then compares as well).
  bool allBeatenAfter(Clock::time_point t) const {
    for (const auto& n : o_.expect) {
      const auto it = beats_.find(n);
      if (it == beats_.end()) return false;
      if (it->second.received < t && it->second.msg.state != "stopping") return false;
    }
    return true;
  }

  std::int64_t expectedFor(const std::string& node) {
    std::int64_t expected = 0;
    for (const auto& channel : listenedChannels(node)) expected += sent_[channel];
    return expected;
  }

  bool allCounted() {
    for (const auto& n : o_.expect) {
      const heartbeat_t& beat = beats_[n].msg;
      if (beat.state != "stopping" && beat.decode_errors - before_[n] < expectedFor(n)) {
        return false;
      }
    }
    return true;
  }

  void send() {
    const auto& table = channels();
    const auto period = std::chrono::duration<double>(1.0 / o_.rate);
    const auto total = static_cast<std::int64_t>(o_.rate * o_.seconds);
    const auto start = Clock::now();
    for (std::int64_t i = 0; i < total && !LcmNode::stopRequested(); ++i) {
      const Channel& c = table[static_cast<std::size_t>(i) % table.size()];
      const auto kind = static_cast<Kind>((i / static_cast<std::int64_t>(table.size())) % kKinds);
      const std::vector<std::uint8_t> bytes = makeGarbage(c.type, kind, rng_);
      node_.lcm().publish(c.name, bytes.data(), static_cast<unsigned>(bytes.size()));
      ++sent_[c.name];
      ++sent_kind_[kindName(kind)];
      node_.lcm().handleTimeout(0);  // keep the HEARTBEAT queue short
      // Pacing a load generator on the wall clock (not synchronisation).
      std::this_thread::sleep_until(start +
                                    std::chrono::duration_cast<Clock::duration>((i + 1) * period));
    }
    end_ = Clock::now();
    achieved_rate_ =
        static_cast<double>(total) / std::chrono::duration<double>(end_ - start).count();
  }

  int report(bool heard, const std::string& problem) {
    bool ok = heard;
    nlohmann::json nodes = nlohmann::json::object();
    for (const auto& n : o_.expect) {
      const std::int64_t expected = expectedFor(n);
      const auto it = beats_.find(n);
      const std::int64_t counted =
          it == beats_.end() ? -1 : it->second.msg.decode_errors - before_[n];
      nodes[n] = {{"expected", expected},
                  {"counted", counted},
                  {"state", it == beats_.end() ? "" : it->second.msg.state}};
      if (counted != expected) {
        ok = false;
        logWarn(n, ": counted ", counted, " decode errors, ", expected, " sent on its channels");
      }
    }
    std::int64_t total = 0;
    for (const auto& [c, k] : sent_) total += k;
    const nlohmann::json out = {{"ok", ok},
                                {"sent", total},
                                {"rate", achieved_rate_},
                                {"per_channel", sent_},
                                {"per_kind", sent_kind_},
                                {"nodes", nodes},
                                {"problem", problem}};
    std::cout << out.dump() << std::endl;
    if (!problem.empty()) logError(problem);
    return ok ? kExitOk : kExitFailure;
  }

  Options o_;
  LcmNode node_;
  std::mt19937_64 rng_;
  std::map<std::string, Beat> beats_;
  std::map<std::string, std::int64_t> before_;
  std::map<std::string, std::int64_t> sent_;
  std::map<std::string, std::int64_t> sent_kind_;
  Clock::time_point end_{};
  double achieved_rate_ = 0.0;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "marblebot-bus-fuzz: sends undecodable messages (random bytes, truncated, wrong\n"
      "fingerprint, another type) round robin on every channel of DESIGN.md at --rate for\n"
      "--seconds, then checks each --expect node's HEARTBEAT counted them as decode errors."};
  Options o;
  std::string expect = "sim,perception,control,planner";
  addLcmUrlOption(app, o.url);
  app.add_option("--rate", o.rate, "messages per second, all channels together")
      ->check(CLI::PositiveNumber);
  app.add_option("--seconds", o.seconds, "how long to send")->check(CLI::NonNegativeNumber);
  app.add_option("--seed", o.seed, "seed of the garbage");
  app.add_option("--expect", expect,
                 "comma list of nodes (sim, perception, control, planner, learner) to wait "
                 "for and check")
      ->capture_default_str();
  app.add_option("--timeout", o.timeout, "wall seconds for the whole run")->capture_default_str();
  return runMain("marblebot-bus-fuzz", app, argc, argv, [&] {
    std::stringstream list(expect);
    for (std::string n; std::getline(list, n, ',');) {
      if (n.empty()) continue;
      const std::string name = "marblebot-" + n;
      if (listenedChannels(name).empty())
        throw CLI::ValidationError("--expect", "unknown node " + n);
      o.expect.push_back(name);
    }
    BusFuzz fuzz(o);
    return fuzz.run();
  });
}
