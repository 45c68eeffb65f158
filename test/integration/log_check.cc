// log_check counts|compare|gap: what the fault, determinism and nothing-lost tests read
// from an lcm-logger file.
//   counts LOG            one JSON object: messages per channel.
//   compare A B           the two logs hold the same messages, channel by channel and in
//                         order, byte for byte, apart from the wall-clock ones: HEARTBEAT
//                         and SIM_STATUS are paced by the wall clock (1 Hz) and carry wall
//                         time, so they are left out, as is PROBE_PING (launch's check that
//                         the logger records). The log's own timestamps are wall time and
//                         are never compared. Exit 0 when identical.
//   gap LOG --channel C   the longest silence of channel C (by its messages' utime, the
//                         first field of every marblebot type) and how soon the robot was at
//                         rest in it (POSE_TRUTH |v| < 0.02 m/s and |w| < 0.05 rad/s from
//                         then to the end of the gap) and when it began to brake (its wheel
//                         speed |v| + 0.17 |w| falling from then until at rest), as JSON,
//                         simulation seconds after the channel's last message.
//   wait-sim-time S       live: exits 0 once a POSE_TRUTH with utime >= S seconds arrives
//                         (and, with --min-speed V, |v| >= V m/s: the robot under way),
//                         1 after --timeout wall seconds: a test's "mid-run".
//   wait-state STATE NODE... live: exits 0 once every NODE's HEARTBEAT has said STATE.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <lcm/lcm-cpp.hpp>
#include <map>
#include <marblebot/heartbeat_t.hpp>
#include <marblebot/pose2d_t.hpp>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "test/support/fnv1a.h"

namespace {

using marblebot::test::fnv1a;

// Every marblebot type starts with int64 utime, right after LCM's 8-byte fingerprint.
bool utimeOf(const lcm::LogEvent& e, std::int64_t* utime) {
  if (e.datalen < 16) return false;
  const auto* p = static_cast<const unsigned char*>(e.data) + 8;
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | p[i];
  *utime = static_cast<std::int64_t>(v);
  return true;
}

// Calls f(event) for every event of the log; false when it cannot be opened.
template <class F>
bool forEachEvent(const std::string& path, F&& f) {
  lcm::LogFile log(path, "r");
  if (!log.good()) {
    std::fprintf(stderr, "log_check: %s: cannot open the LCM log\n", path.c_str());
    return false;
  }
  while (const lcm::LogEvent* e = log.readNextEvent()) f(*e);
  return true;
}

int counts(const std::string& path) {
  std::map<std::string, std::int64_t> n;
  if (!forEachEvent(path, [&](const lcm::LogEvent& e) { ++n[e.channel]; })) return 1;
  std::printf("%s\n", nlohmann::json(n).dump().c_str());
  return 0;
}

const std::set<std::string> kWallChannels = {"HEARTBEAT", "SIM_STATUS", "PROBE_PING"};

using Hashes = std::map<std::string, std::vector<std::uint64_t>>;

bool hashes(const std::string& path, Hashes* out) {
  return forEachEvent(path, [&](const lcm::LogEvent& e) {
    if (kWallChannels.count(e.channel) == 0) (*out)[e.channel].push_back(fnv1a(e.data, e.datalen));
  });
}

int compare(const std::string& a_path, const std::string& b_path) {
  Hashes a, b;
  if (!hashes(a_path, &a) || !hashes(b_path, &b)) return 1;
  std::set<std::string> channels;
  for (const auto& [c, v] : a) channels.insert(c);
  for (const auto& [c, v] : b) channels.insert(c);
  bool same = !channels.empty();
  std::int64_t total = 0;
  for (const std::string& c : channels) {
    const auto& x = a[c];
    const auto& y = b[c];
    const auto diff = std::mismatch(x.begin(), x.end(), y.begin(), y.end());
    if (diff.first == x.end() && diff.second == y.end()) {
      std::printf("%-16s %8zu identical\n", c.c_str(), x.size());
      total += static_cast<std::int64_t>(x.size());
      continue;
    }
    same = false;
    std::printf("%-16s %8zu vs %zu: first difference at message %td\n", c.c_str(), x.size(),
                y.size(), diff.first - x.begin());
  }
  std::printf("%s: %lld messages on %zu channels (%s left out: wall clock)\n",
              same ? "identical" : "DIFFERENT", static_cast<long long>(total), channels.size(),
              "HEARTBEAT, SIM_STATUS, PROBE_PING");
  return same ? 0 : 1;
}

int gap(const std::string& path, const std::string& channel) {
  std::vector<std::int64_t> times;
  struct Pose {
    std::int64_t utime;
    double v, w;
  };
  std::vector<Pose> poses;
  const bool ok = forEachEvent(path, [&](const lcm::LogEvent& e) {
    std::int64_t t = 0;
    if (e.channel == channel && utimeOf(e, &t)) times.push_back(t);
    if (e.channel == "POSE_TRUTH") {
      marblebot::pose2d_t p{};
      if (p.decode(e.data, 0, e.datalen) >= 0) poses.push_back({p.utime, p.v, p.omega});
    }
  });
  if (!ok) return 1;
  if (times.size() < 2) {
    std::fprintf(stderr, "log_check: %s: fewer than 2 messages on %s\n", path.c_str(),
                 channel.c_str());
    return 1;
  }
  std::sort(times.begin(), times.end());
  std::size_t at = 1;
  for (std::size_t i = 1; i < times.size(); ++i) {
    if (times[i] - times[i - 1] > times[at] - times[at - 1]) at = i;
  }
  const std::int64_t t0 = times[at - 1], t1 = times[at];
  // The earliest pose in the gap from which the robot stays at rest until the gap ends.
  std::sort(poses.begin(), poses.end(),
            [](const Pose& x, const Pose& y) { return x.utime < y.utime; });
  std::int64_t rest = -1, brake = -1;
  double v_at_t0 = 0.0, last_speed = 1e9;
  double v_peak = 0.0, w_peak = 0.0;  // the fastest it went in the gap before it was at rest
  for (const Pose& p : poses) {
    if (p.utime <= t0) v_at_t0 = p.v;
    if (p.utime < t0 || p.utime > t1) continue;
    const bool still = std::fabs(p.v) < 0.02 && std::fabs(p.w) < 0.05;
    const double speed = std::fabs(p.v) + 0.17 * std::fabs(p.w);  // 0.17 m: half the track
    // Braking: the start of the run of poses whose speed never rises again.
    if (rest >= 0 && !still) rest = -1, brake = -1, v_peak = 0.0, w_peak = 0.0;
    if (rest < 0)
      v_peak = std::max(v_peak, std::fabs(p.v)), w_peak = std::max(w_peak, std::fabs(p.w));
    if (rest < 0 && (brake < 0 || speed > last_speed + 1e-3)) brake = p.utime;
    last_speed = speed;
    if (still && rest < 0) rest = p.utime;
  }
  const nlohmann::json out{
      {"channel", channel},
      {"last_before", t0 * 1e-6},
      {"first_after", t1 * 1e-6},
      {"gap", (t1 - t0) * 1e-6},
      {"v_at_last", v_at_t0},
      {"v_peak", v_peak},
      {"w_peak", w_peak},
      {"at_rest", rest < 0 ? nlohmann::json(nullptr) : nlohmann::json(rest * 1e-6)},
      {"rest_after", rest < 0 ? nlohmann::json(nullptr) : nlohmann::json((rest - t0) * 1e-6)},
      {"brake_after", rest < 0 ? nlohmann::json(nullptr) : nlohmann::json((brake - t0) * 1e-6)}};
  std::printf("%s\n", out.dump().c_str());
  return 0;
}

int waitSimTime(double seconds, double min_speed, double timeout) {
  lcm::LCM lcm(std::getenv("LCM_DEFAULT_URL") ? std::getenv("LCM_DEFAULT_URL") : "");
  if (!lcm.good()) return 1;
  bool reached = false;
  struct Context {
    bool* reached;
    std::int64_t at;
    double min_speed;
  } context{&reached, static_cast<std::int64_t>(seconds * 1e6), min_speed};
  lcm.subscribeFunction(
      "POSE_TRUTH",
      +[](const lcm::ReceiveBuffer* buffer, const std::string&, Context* c) {
        marblebot::pose2d_t p{};
        if (p.decode(buffer->data, 0, buffer->data_size) >= 0 && p.utime >= c->at &&
            std::fabs(p.v) >= c->min_speed) {
          *c->reached = true;
        }
      },
      &context);
  const auto start = std::chrono::steady_clock::now();
  while (!reached) {
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > timeout) {
      std::fprintf(stderr, "log_check: no POSE_TRUTH at %g s within %g s\n", seconds, timeout);
      return 1;
    }
    lcm.handleTimeout(100);
  }
  return 0;
}

int waitState(const std::string& state, const std::vector<std::string>& nodes, double timeout) {
  lcm::LCM lcm(std::getenv("LCM_DEFAULT_URL") ? std::getenv("LCM_DEFAULT_URL") : "");
  if (!lcm.good()) return 1;
  struct Context {
    std::string state;
    std::set<std::string> waiting;
  } context{state, std::set<std::string>(nodes.begin(), nodes.end())};
  lcm.subscribeFunction(
      "HEARTBEAT",
      +[](const lcm::ReceiveBuffer* buffer, const std::string&, Context* c) {
        marblebot::heartbeat_t beat;
        if (beat.decode(buffer->data, 0, buffer->data_size) >= 0 && beat.state == c->state &&
            c->waiting.erase(beat.node) > 0) {
          std::printf("%s: %s\n", beat.node.c_str(), beat.state.c_str());
        }
      },
      &context);
  const auto start = std::chrono::steady_clock::now();
  while (!context.waiting.empty()) {
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > timeout) {
      for (const auto& n : context.waiting) {
        std::fprintf(stderr, "log_check: %s never said '%s' within %g s\n", n.c_str(),
                     state.c_str(), timeout);
      }
      return 1;
    }
    lcm.handleTimeout(100);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Counts, compares and reads gaps in lcm-logger files."};
  app.require_subcommand(1);
  std::string log, a, b, channel;
  auto* c = app.add_subcommand("counts", "messages per channel, JSON");
  c->add_option("log", log)->required();
  auto* cmp = app.add_subcommand("compare", "identical apart from the wall-clock channels");
  cmp->add_option("a", a)->required();
  cmp->add_option("b", b)->required();
  auto* g = app.add_subcommand("gap", "the longest silence of a channel, and the robot in it");
  g->add_option("log", log)->required();
  g->add_option("--channel", channel)->required();
  double at = 0, timeout = 60, min_speed = 0;
  auto* w = app.add_subcommand("wait-sim-time", "live: until POSE_TRUTH reaches S seconds");
  w->add_option("seconds", at)->required();
  w->add_option("--timeout", timeout, "wall seconds");
  w->add_option("--min-speed", min_speed, "m/s the robot must be driving at");
  std::string state;
  std::vector<std::string> nodes;
  auto* ws = app.add_subcommand("wait-state", "live: until every node's HEARTBEAT says STATE");
  ws->add_option("state", state)->required();
  ws->add_option("nodes", nodes)->required();
  ws->add_option("--timeout", timeout, "wall seconds");
  CLI11_PARSE(app, argc, argv);
  if (ws->parsed()) return waitState(state, nodes, timeout);
  if (w->parsed()) return waitSimTime(at, min_speed, timeout);
  if (c->parsed()) return counts(log);
  if (cmp->parsed()) return compare(a, b);
  return gap(log, channel);
}
