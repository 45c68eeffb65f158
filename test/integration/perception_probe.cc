// perception_probe: drives a real marblebot-perception process over LCM. It publishes a
// few ticks of POSE_TRUTH + SCAN + CAMERA of a hand-made scene (a wall 4 m ahead, a
// marble in front of it, the same marble drawn in the camera frame), plus bad messages
// (wrong beam count, all-NaN scan, empty scan, wrong-size image), and checks the answers:
// LINES with the wall and MARBLES_LIDAR with the marble for every tick sent,
// MARBLES_CAMERA with the marble, MARBLES with a stable id, and a HEARTBEAT whose state
// counted each bad message as its own kind. Each tick is re-sent until its answer
// arrives (the node may still be starting): the answers are the synchronisation.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <marblebot/heartbeat_t.hpp>
#include <marblebot/image_t.hpp>
#include <marblebot/laser_scan_t.hpp>
#include <marblebot/line_list_t.hpp>
#include <marblebot/marble_list_t.hpp>
#include <marblebot/pose2d_t.hpp>
#include <set>
#include <sstream>
#include <vector>

#include "common/cli.h"
#include "common/lcm_node.h"
#include "test/perception/synthetic.h"
#include "test/support/messages.h"

namespace {

using namespace marblebot;
namespace pt = marblebot::perception::testing;
using test::poseMessage;

const Vec2 kMarble(3.0, 0.3);

laser_scan_t scanMessage(std::int64_t tick, int beams) {
  pt::SyntheticWorld world{{{{4.0, -10}, {4.0, 10}}}, {{kMarble, 0.4899}}};
  // The synthetic scan has the reference lidar's geometry over `beams` beams, as the message.
  return test::scanMessage(tick, pt::makeScan(world, Pose2D{}, 0.0, 1, beams).ranges);
}

image_t imageMessage(std::int64_t tick, int width = 320) {
  pt::SyntheticImage image;
  const Vec2 from_camera = kMarble - Vec2(0.2, 0.0);
  image.drawMarble(std::hypot(from_camera.norm(), 0.15),
                   std::atan2(from_camera.y(), from_camera.x()));
  image_t m;
  m.utime = tick * 100000;
  m.tick = tick;
  m.width = width;
  m.height = 240;
  m.row_stride = 3 * width;
  m.pixel_format = image_t::PIXEL_FORMAT_RGB8;
  m.fx = m.fy = static_cast<float>(image.fx);
  m.cx = 160;
  m.cy = 120;
  m.mount_x = 0.2f;
  m.mount_height = 0.35f;
  m.data.assign(image.rgb.data, image.rgb.data + 3 * 320 * 240);
  m.data.resize(static_cast<std::size_t>(m.row_stride) * 240);
  m.size = static_cast<int>(m.data.size());
  return m;
}

// The per-kind drop counts marblebot-perception puts in its HEARTBEAT state:
// "running; dropped CAMERA.size=1 SCAN.beam_count=2".
std::map<std::string, std::int64_t> dropKinds(const std::string& state) {
  std::map<std::string, std::int64_t> kinds;
  const auto at = state.find("dropped ");
  if (at == std::string::npos) return kinds;
  std::istringstream words(state.substr(at + 8));
  std::string word;
  while (words >> word) {
    const auto eq = word.find('=');
    if (eq != std::string::npos) kinds[word.substr(0, eq)] = std::stoll(word.substr(eq + 1));
  }
  return kinds;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Publishes synthetic sensor ticks to marblebot-perception and checks its answers."};
  std::string url;
  int ticks = 5;
  std::string mode = "live";
  app.add_option("--ticks", ticks, "good ticks to send");
  app.add_option("--mode", mode,
                 "live: publish and check answers (and bad input); ping: publish one "
                 "PROBE_PING and exit; listen: only check the answers to --ticks ticks")
      ->check(CLI::IsMember({"live", "ping", "listen"}));
  addLcmUrlOption(app, url);
  return runMain("perception_probe", app, argc, argv, [&] {
    LcmNode node("perception_probe", resolveLcmUrl(url));
    if (mode == "ping") {
      node.publish("PROBE_PING", poseMessage(0));
      return 0;
    }
    // Per tick, whether each answer came and was right (a wrong answer is counted apart).
    std::set<std::int64_t> lines_good, lidar_good, camera_good;
    int lines_bad = 0, lidar_bad = 0, camera_bad = 0;
    std::int64_t fused_tick = -1, camera_tick = -1;
    std::set<int> fused_ids;
    int fused_count = 0;
    int fused_source = -1;  // of the last list's marble: seen by both sensors, SOURCE_FUSED
    std::int64_t dropped = 0;
    std::map<std::string, std::int64_t> drop_kinds;
    node.subscribe<line_list_t>("LINES", [&](const line_list_t& m) {
      bool wall = false;
      for (const auto& l : m.lines) wall |= std::abs(l.r - 4.0) < 0.03 && std::abs(l.alpha) < 0.02;
      if (wall) {
        lines_good.insert(m.tick);
      } else {
        ++lines_bad;
      }
    });
    node.subscribe<marble_list_t>("MARBLES_LIDAR", [&](const marble_list_t& m) {
      if (m.nmarbles == 1 &&
          std::hypot(m.marbles[0].x - kMarble.x(), m.marbles[0].y - kMarble.y()) < 0.03) {
        lidar_good.insert(m.tick);
      } else {
        ++lidar_bad;
      }
    });
    node.subscribe<marble_list_t>("MARBLES_CAMERA", [&](const marble_list_t& m) {
      camera_tick = std::max(camera_tick, m.tick);
      if (m.nmarbles == 1 &&
          std::hypot(m.marbles[0].x - kMarble.x(), m.marbles[0].y - kMarble.y()) < 0.25) {
        camera_good.insert(m.tick);
      } else {
        ++camera_bad;
      }
    });
    node.subscribe<marble_list_t>("MARBLES", [&](const marble_list_t& m) {
      fused_tick = std::max(fused_tick, m.tick);
      for (const auto& mm : m.marbles) fused_ids.insert(mm.id);
      fused_count = m.nmarbles;
      if (m.nmarbles == 1) fused_source = m.marbles[0].source;
    });
    node.subscribe<heartbeat_t>("HEARTBEAT", [&](const heartbeat_t& h) {
      if (h.node != "marblebot-perception") return;
      dropped = h.dropped;
      drop_kinds = dropKinds(h.state);
    });
    // Every tick in [0, last] answered right on LINES and MARBLES_LIDAR, nothing wrong.
    auto scansAnswered = [&](std::int64_t last) {
      for (std::int64_t t = 0; t <= last; ++t) {
        if (!lines_good.count(t) || !lidar_good.count(t)) return false;
      }
      return lines_bad == 0 && lidar_bad == 0;
    };
    auto report = [&](const char* label) {
      std::cout << "perception_probe " << label << ": LINES right for " << lines_good.size()
                << " ticks (" << lines_bad << " wrong), MARBLES_LIDAR " << lidar_good.size() << " ("
                << lidar_bad << " wrong), MARBLES_CAMERA " << camera_good.size() << " ("
                << camera_bad << " wrong), fused ids " << fused_ids.size() << " (last list "
                << fused_count << "), last tick " << fused_tick << ", dropped " << dropped;
      for (const auto& [kind, n] : drop_kinds) std::cout << ' ' << kind << '=' << n;
      std::cout << '\n';
    };

    if (mode == "listen") {
      // Answers to a replayed log. The node or this listener may start during the first
      // playback: wait (bounded) until the answers show the whole story, the log being
      // replayed meanwhile.
      for (int k = 0; k < 6000 && (!scansAnswered(ticks - 1) || fused_ids.empty() ||
                                   camera_good.empty() || fused_tick < ticks - 1);
           ++k) {
        node.spinOnce(10);
      }
      report("listen");
      return scansAnswered(ticks - 1) && !camera_good.empty() && camera_bad == 0 &&
                     fused_ids.size() == 1 && fused_tick >= ticks - 1
                 ? 0
                 : 1;
    }
    for (std::int64_t tick = 0; tick < ticks; ++tick) {
      for (int attempt = 0; attempt < 200 && (fused_tick < tick || camera_tick < tick); ++attempt) {
        node.publish("CAMERA", imageMessage(tick));
        node.publish("POSE_TRUTH", poseMessage(tick));
        node.publish("SCAN", scanMessage(tick, 200));
        for (int k = 0; k < 10 && (fused_tick < tick || camera_tick < tick); ++k) node.spinOnce(10);
      }
      if (fused_tick < tick) {
        std::cerr << "perception_probe: no MARBLES for tick " << tick << '\n';
        return 1;
      }
    }
    // Bad input, one message of each kind per round: the node must count each as its own
    // kind (HEARTBEAT state), drop it and still answer the next good tick. The HEARTBEAT
    // (1 Hz of wall time) reports the counts; the round repeats until it does, since UDP
    // may lose a large frame. Re-sent good ticks are counted as duplicates.
    laser_scan_t nan_scan = scanMessage(ticks, 200);
    for (auto& r : nan_scan.ranges) r = std::nanf("");
    laser_scan_t empty = scanMessage(ticks, 200);
    empty.ranges.clear();
    empty.nranges = 0;
    const std::int64_t next = ticks;
    const std::vector<std::string> bad_kinds = {"SCAN.beam_count", "SCAN.no_reading", "SCAN.empty",
                                                "CAMERA.size"};
    auto allCounted = [&] {
      for (const auto& kind : bad_kinds) {
        if (!drop_kinds.count(kind)) return false;
      }
      return true;
    };
    int rounds = 0;
    for (; rounds < 100 && (fused_tick < next || !allCounted()); ++rounds) {
      node.publish("SCAN", scanMessage(next, 150));
      node.publish("SCAN", nan_scan);
      node.publish("SCAN", empty);
      node.publish("CAMERA", imageMessage(next, 300));
      node.publish("POSE_TRUTH", poseMessage(next));
      node.publish("SCAN", scanMessage(next, 200));
      for (int k = 0; k < 10; ++k) node.spinOnce(10);
    }
    report("live");
    bool ok = scansAnswered(next) && camera_bad == 0 && fused_ids.size() == 1 && fused_count == 1 &&
              fused_tick >= next;
    if (fused_source != marble_t::SOURCE_FUSED) {
      std::cerr << "perception_probe: MARBLES source " << fused_source
                << ", expected SOURCE_FUSED (lidar and camera both see the marble)\n";
      ok = false;
    }
    for (std::int64_t t = 0; t < ticks; ++t) ok &= camera_good.count(t) == 1;
    // Each kind counted as that kind, at most once per round sent; nothing else dropped but
    // re-sent ticks; the kinds add up to the total.
    std::int64_t sum = 0;
    for (const auto& [kind, n] : drop_kinds) {
      sum += n;
      const bool expected = std::find(bad_kinds.begin(), bad_kinds.end(), kind) != bad_kinds.end();
      if (expected && (n < 1 || n > rounds)) {
        std::cerr << "perception_probe: " << kind << " counted " << n << " times in " << rounds
                  << " rounds\n";
        ok = false;
      }
      if (!expected && kind != "SCAN.duplicate" && kind != "CAMERA.duplicate") {
        std::cerr << "perception_probe: unexpected drops of kind " << kind << '\n';
        ok = false;
      }
    }
    if (!allCounted() || sum != dropped) {
      std::cerr << "perception_probe: drop kinds missing or not adding up to " << dropped << '\n';
      ok = false;
    }
    return ok ? 0 : 1;
  });
}
