// sim_recorder record|compare: the lockstep determinism check over real LCM.
//   record --out FILE --script S: logs every SCAN, CAMERA (hashed), ODOM, POSE_TRUTH and
//     MARBLE_EVENT in arrival order with full precision; publishes a HEARTBEAT (so the sim
//     can --expect it before tick 0) and exits when the sim's HEARTBEAT says "stopping".
//     It is the sim's lockstep peer itself: it answers tick k with DRIVE k (from the drive
//     script, played on simulation time) only once it has recorded POSE_TRUTH k, the
//     tick's last message. So the sim can never run ahead of the recording: a recorder
//     beside a separate driver lost messages on a loaded machine (the sim ran on while the
//     recorder was descheduled, and the socket's buffer overflowed with camera frames).
//   compare A B: the two logs must agree message for message (numbers within 1e-9); also
//     prints the MARBLE_EVENT sequence and the final POSE_TRUTH. Exit 0 when they agree.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <marblebot/drive_command_t.hpp>
#include <marblebot/heartbeat_t.hpp>
#include <marblebot/image_t.hpp>
#include <marblebot/laser_scan_t.hpp>
#include <marblebot/marble_event_t.hpp>
#include <marblebot/pose2d_t.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "common/cli.h"
#include "common/lcm_node.h"
#include "sim/drive_script.h"
#include "test/support/fnv1a.h"

namespace {

using namespace marblebot;

using marblebot::test::fnv1a;

std::string fmt(const char* format, auto... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, format, args...);
  return buffer;
}

int record(const std::string& out, const std::string& name, double timeout,
           const std::string& script, const sim::ScriptSpeeds& speeds) {
  LcmNode node(name, resolveLcmUrl(""));
  const auto segments = sim::parseDriveScript(script, speeds);
  std::vector<std::string> lines;
  bool stopping = false;
  std::int64_t start_utime = -1;
  // Tick k is all in once its POSE_TRUTH is: the drive for it goes out only then.
  auto answer = [&](const pose2d_t& m) {
    if (start_utime < 0) start_utime = m.utime;
    const double elapsed = 1e-6 * static_cast<double>(m.utime - start_utime);
    const sim::DriveCommand c = sim::scriptCommandOver(segments, elapsed, 0.1);
    drive_command_t drive{};
    drive.utime = m.utime;
    drive.tick = m.tick;
    drive.linear = c.linear;
    drive.angular = c.angular;
    node.publish("DRIVE", drive);
  };
  auto pose = [&](const std::string& channel) {
    node.subscribe<pose2d_t>(channel, [&, channel](const pose2d_t& m) {
      lines.push_back(fmt("%s %lld %lld %.17g %.17g %.17g %.17g %.17g", channel.c_str(),
                          static_cast<long long>(m.tick), static_cast<long long>(m.utime), m.x, m.y,
                          m.theta, m.v, m.omega));
      if (channel == "POSE_TRUTH") answer(m);
    });
  };
  pose("POSE_TRUTH");
  pose("ODOM");
  node.subscribe<laser_scan_t>("SCAN", [&](const laser_scan_t& m) {
    lines.push_back(fmt(
        "SCAN %lld %lld %d %016llx", static_cast<long long>(m.tick),
        static_cast<long long>(m.utime), m.nranges,
        static_cast<unsigned long long>(fnv1a(m.ranges.data(), m.ranges.size() * sizeof(float)))));
  });
  node.subscribe<image_t>("CAMERA", [&](const image_t& m) {
    lines.push_back(fmt("CAMERA %lld %lld %d %016llx", static_cast<long long>(m.tick),
                        static_cast<long long>(m.utime), m.size,
                        static_cast<unsigned long long>(fnv1a(m.data.data(), m.data.size()))));
  });
  node.subscribe<marble_event_t>("MARBLE_EVENT", [&](const marble_event_t& m) {
    lines.push_back(fmt("MARBLE_EVENT %lld %d %.17g %.17g %d %d %d %d",
                        static_cast<long long>(m.utime), m.id, m.x, m.y, m.room,
                        m.collected ? 1 : 0, m.remaining, m.total));
  });
  node.subscribe<heartbeat_t>("HEARTBEAT", [&](const heartbeat_t& m) {
    if (m.node == "marblebot-sim" && m.state == "stopping") stopping = true;
  });
  const auto start = std::chrono::steady_clock::now();
  while (!stopping && node.spinOnce(100)) {
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > timeout) {
      std::cerr << "sim_recorder: the sim did not stop within " << timeout << " s\n";
      return 1;
    }
  }
  std::ofstream file(out);
  for (const auto& line : lines) file << line << '\n';
  std::cerr << "sim_recorder: " << lines.size() << " messages to " << out << '\n';
  return stopping ? 0 : 1;
}

std::vector<std::string> readLines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Equal field by field; numbers may differ by 1e-9.
bool sameLine(const std::string& a, const std::string& b) {
  if (a == b) return true;
  std::istringstream ia(a), ib(b);
  std::string fa, fb;
  while (true) {
    const bool more_a = static_cast<bool>(ia >> fa), more_b = static_cast<bool>(ib >> fb);
    if (more_a != more_b) return false;
    if (!more_a) return true;
    if (fa == fb) continue;
    char* end_a = nullptr;
    char* end_b = nullptr;
    const double va = std::strtod(fa.c_str(), &end_a), vb = std::strtod(fb.c_str(), &end_b);
    if (*end_a || *end_b || !(std::fabs(va - vb) <= 1e-9)) return false;
  }
}

int compare(const std::string& a_path, const std::string& b_path, int min_events) {
  const auto a = readLines(a_path), b = readLines(b_path);
  int events = 0;
  std::string last_truth;
  for (const auto& line : a) {
    if (line.rfind("MARBLE_EVENT", 0) == 0) {
      ++events;
      std::cout << "  " << line << '\n';
    }
    if (line.rfind("POSE_TRUTH", 0) == 0) last_truth = line;
  }
  std::cout << "sim_recorder compare: " << a.size() << " vs " << b.size() << " messages, " << events
            << " marble events, final " << last_truth << '\n';
  if (a.empty() || last_truth.empty()) {
    std::cout << "FAIL: nothing recorded\n";
    return 1;
  }
  if (events < min_events) {
    std::cout << "FAIL: fewer than " << min_events << " marble events\n";
    return 1;
  }
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    if (!sameLine(a[i], b[i])) {
      std::cout << "FAIL: message " << i << " differs:\n  " << a[i] << "\n  " << b[i] << '\n';
      return 1;
    }
  }
  if (a.size() != b.size()) {
    std::cout << "FAIL: different message counts\n";
    return 1;
  }
  std::cout << "identical runs\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Records a simulator run over LCM, or compares two recordings."};
  app.require_subcommand(1);
  std::string out, name = "sim-recorder", a, b, script;
  sim::ScriptSpeeds speeds;
  double timeout = 60;
  int min_events = 1;
  auto* rec = app.add_subcommand("record", "record one run");
  rec->add_option("--out", out, "log file")->required();
  rec->add_option("--name", name, "node name in HEARTBEAT");
  rec->add_option("--timeout", timeout, "wall seconds before giving up");
  rec->add_option("--script", script, "the drive script (marblebot-smoke-drive's syntax)")
      ->required();
  rec->add_option("--speed", speeds.linear, "m/s for forward/back");
  rec->add_option("--turn-rate", speeds.angular, "rad/s for turns");
  auto* cmp = app.add_subcommand("compare", "compare two logs");
  cmp->add_option("a", a)->required();
  cmp->add_option("b", b)->required();
  cmp->add_option("--min-events", min_events, "marble events the run must have");
  return runMain("sim_recorder", app, argc, argv, [&] {
    return rec->parsed() ? record(out, name, timeout, script, speeds) : compare(a, b, min_events);
  });
}
