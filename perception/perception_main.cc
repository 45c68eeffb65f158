// marblebot-perception: the LCM wrapper around perception::Pipeline.
// SCAN + POSE → LINES, MARBLES_LIDAR, MARBLES (every scan, tagged with its tick);
// CAMERA + POSE → MARBLES_CAMERA; MARBLE_EVENT removes collected marbles; MAP at 1 Hz of
// simulation time; the map is written as PNG + YAML on exit with --map-out.
// Every SCAN and CAMERA tick is answered or counted as skipped (HEARTBEAT, exit summary):
// by default each is processed in order (lockstep); with --realtime LCM's queue is
// drained first and only the newest scan and frame are processed, the rest skipped.
#include <CLI/CLI.hpp>
#include <iostream>
#include <map>
#include <marblebot/image_t.hpp>
#include <marblebot/laser_scan_t.hpp>
#include <marblebot/line_list_t.hpp>
#include <marblebot/marble_event_t.hpp>
#include <marblebot/marble_list_t.hpp>
#include <marblebot/occupancy_grid_t.hpp>
#include <marblebot/pose2d_t.hpp>

#include "common/cli.h"
#include "common/lcm_node.h"
#include "common/log.h"
#include "common/pose_message.h"
#include "common/scan_message.h"
#include "common/world.h"
#include "perception/frame_message.h"
#include "perception/pipeline.h"
#include "perception/sensor_pairing.h"

namespace {

using namespace marblebot;
using namespace marblebot::perception;

marble_t toMessage(int id, const Vec2& world, const Pose2D& robot, double radius, double confidence,
                   std::int8_t source) {
  marble_t m;
  m.id = id;
  m.x = world.x();
  m.y = world.y();
  const Vec2 local = toLocal(robot, world);
  m.range = local.norm();
  m.bearing = std::atan2(local.y(), local.x());
  m.radius = radius;
  m.confidence = confidence;
  m.source = source;
  return m;
}

// Bad input of each kind (channel.kind, e.g. SCAN.beam_count), counted apart so that the
// HEARTBEAT state and the exit log tell what was dropped.
class DropCounts {
 public:
  // Counts one; true when it is worth a log line (the first of a kind and every 100th).
  bool add(const std::string& channel, const std::string& kind) {
    return counts_[channel + "." + kind]++ % 100 == 0;
  }
  std::int64_t of(const std::string& channel, const std::string& kind) const {
    const auto it = counts_.find(channel + "." + kind);
    return it == counts_.end() ? 0 : it->second;
  }
  // "CAMERA.size=1 SCAN.beam_count=2", sorted by name; empty when nothing was dropped.
  std::string summary() const {
    std::string out;
    for (const auto& [name, n] : counts_)
      out += (out.empty() ? "" : " ") + name + "=" + std::to_string(n);
    return out;
  }

 private:
  std::map<std::string, std::int64_t> counts_;
};

class PerceptionNode {
 public:
  PerceptionNode(LcmNode* node, PipelineConfig config, std::string pose_channel, bool realtime)
      : node_(*node),
        pose_channel_(std::move(pose_channel)),
        pipeline_(std::move(config)),
        realtime_(realtime) {
    node_.subscribe<pose2d_t>(pose_channel_, [this](const pose2d_t& m) { onPose(m); });
    node_.subscribe<laser_scan_t>("SCAN", [this](const laser_scan_t& m) { onScan(m); });
    node_.subscribe<image_t>("CAMERA", [this](const image_t& m) { onImage(m); });
    node_.subscribe<marble_event_t>("MARBLE_EVENT",
                                    [this](const marble_event_t& m) { onEvent(m); });
  }

  const Pipeline& pipeline() const { return pipeline_; }
  const DropCounts& drops() const { return drops_; }

  // Realtime: after LCM's queue is drained, what the pairing released is done, newest
  // scan and newest frame only (see act()).
  void actOnNewest() {
    if (!realtime_) return;
    node_.timeWork([&] { actOn(pairing_.takeEvents(), true); });
  }

 private:
  // Bad input is counted (HEARTBEAT `dropped`, and per kind in its state) and dropped.
  void drop(const std::string& channel, const std::string& kind, const std::string& why) {
    node_.countDropped();
    if (drops_.add(channel, kind)) {
      logWarn("dropped ", channel, " (", drops_.of(channel, kind), " of kind ", kind,
              " so far): ", why);
    }
    node_.setState("running; dropped " + drops_.summary());
  }

  void onPose(const pose2d_t& m) {
    const auto pose = poseFromMessage(m);
    if (!pose) return drop(pose_channel_, "not_finite", "x/y/theta: not finite");
    pairing_.addPose(m.tick, *pose);
    act();
  }

  // (LCM's decoder sizes `ranges` and `data` from nranges and size, so those agree.)
  void onScan(const laser_scan_t& m) {
    perception::Scan scan = fromMessage(m);
    if (auto problem = checkScan(scan, pipeline_.config())) {
      return drop("SCAN", problem->kind, problem->why);
    }
    node_.ledger().received("SCAN", m.tick);
    if (!pairing_.addScan(m.tick)) {
      return drop("SCAN", "duplicate", "tick " + std::to_string(m.tick) + " came before");
    }
    scans_[{pairing_.restarts(), m.tick}] = std::move(scan);
    act();
  }

  void onImage(const image_t& m) {
    if (auto problem =
            checkFrame(frameFromMessage(m), m.pixel_format, m.data.size(), pipeline_.config())) {
      return drop("CAMERA", problem->kind, problem->why);
    }
    node_.ledger().received("CAMERA", m.tick);
    if (!pairing_.addFrame(m.tick)) {
      return drop("CAMERA", "duplicate", "tick " + std::to_string(m.tick) + " came before");
    }
    frames_[{pairing_.restarts(), m.tick}] = m;
    act();
  }

  void onEvent(const marble_event_t& m) {
    if (m.collected && pipeline_.fusion().markCollected(Vec2(m.x, m.y))) {
      logInfo("marble collected at (", m.x, ", ", m.y, "): removed from MARBLES");
    }
  }

  // Does what the pairing decided, in its order; in realtime mode later, in actOnNewest.
  void act() {
    if (!realtime_) actOn(pairing_.takeEvents(), false);
  }

  // With `newest_only`, a scan (frame) to process is skipped when a later event processes
  // a newer one: the node is behind, and stale marbles are worth nothing to the robot.
  void actOn(const std::vector<PairingEvent>& events, bool newest_only) {
    std::size_t last_scan = events.size(), last_frame = events.size();
    for (std::size_t i = 0; i < events.size(); ++i) {
      if (events[i].action != PairingEvent::Action::kProcess) continue;
      (events[i].sensor == Sensor::kScan ? last_scan : last_frame) = i;
    }
    for (std::size_t i = 0; i < events.size(); ++i) {
      const PairingEvent& e = events[i];
      const Key key{e.stream, e.tick};
      const char* channel = e.sensor == Sensor::kScan ? "SCAN" : "CAMERA";
      if (newest_only && e.action == PairingEvent::Action::kProcess &&
          i != (e.sensor == Sensor::kScan ? last_scan : last_frame)) {
        node_.ledger().skipped(channel, "superseded");
        scans_.erase(key);
        frames_.erase(key);
        continue;
      }
      switch (e.action) {
        case PairingEvent::Action::kRestart:
          // A simulator reset (fresh marbles) or a log played again: the marble list
          // starts over; the map, of the same world, is kept.
          logInfo("tick went back to ", e.tick,
                  ": the sensor stream restarted, fused marbles cleared");
          pipeline_.fusion() = MarbleFusion(pipeline_.config().fusion);
          break;
        case PairingEvent::Action::kDrop:
          drop(channel, e.kind, e.why);
          node_.ledger().skipped(channel, e.kind);
          scans_.erase(key);
          frames_.erase(key);
          break;
        case PairingEvent::Action::kProcess:
          if (e.sensor == Sensor::kScan) {
            handleScan(e.tick, scans_.at(key), e.pose);
            scans_.erase(key);
          } else {
            handleFrame(frames_.at(key), e.pose);
            frames_.erase(key);
          }
          break;
      }
    }
  }

  void handleFrame(const image_t& m, const Pose2D& pose) {
    const auto marbles = pipeline_.processFrame(m.tick, frameFromMessage(m), pose);
    marble_list_t out;
    out.utime = m.utime;
    out.tick = m.tick;
    for (std::size_t i = 0; i < marbles.size(); ++i) {
      out.marbles.push_back(toMessage(static_cast<int>(i), marbles[i].world, pose,
                                      pipeline_.config().camera.sphere_radius, 1.0,
                                      marble_t::SOURCE_CAMERA));
    }
    out.nmarbles = static_cast<int>(out.marbles.size());
    node_.publish("MARBLES_CAMERA", out);
    node_.ledger().answered("CAMERA", m.tick);
  }

  void handleScan(std::int64_t tick, const perception::Scan& scan, const Pose2D& pose) {
    const ScanResult result = pipeline_.processScan(tick, scan, pose);
    line_list_t lines;
    lines.utime = scan.utime;
    lines.tick = tick;
    lines.frame = line_list_t::FRAME_ROBOT;
    lines.algorithm = algorithmName(pipeline_.config().line_algorithm);
    for (const Line& l : result.lines) {
      line_t out;
      out.r = l.r;
      out.alpha = l.alpha;
      out.x0 = l.p0.x();
      out.y0 = l.p0.y();
      out.x1 = l.p1.x();
      out.y1 = l.p1.y();
      out.npoints = l.npoints;
      out.rms = l.rms;
      lines.lines.push_back(out);
    }
    lines.nlines = static_cast<int>(lines.lines.size());
    node_.publish("LINES", lines);

    marble_list_t lidar;
    lidar.utime = scan.utime;
    lidar.tick = tick;
    for (std::size_t i = 0; i < result.marbles.size(); ++i) {
      const LidarMarble& m = result.marbles[i];
      lidar.marbles.push_back(toMessage(static_cast<int>(i), m.world, pose, m.sphere_radius, 1.0,
                                        marble_t::SOURCE_LIDAR));
    }
    lidar.nmarbles = static_cast<int>(lidar.marbles.size());
    node_.publish("MARBLES_LIDAR", lidar);

    marble_list_t fused;
    fused.utime = scan.utime;
    fused.tick = tick;
    // Confirmed marbles (both sensors: source FUSED) and the candidates one sensor alone has
    // seen (source LIDAR or CAMERA, low confidence); refuted ones are left out.
    for (const MarbleTrack& t : pipeline_.fusion().published()) {
      const bool confirmed = pipeline_.fusion().status(t) == TrackStatus::kConfirmed;
      const std::int8_t source = confirmed           ? marble_t::SOURCE_FUSED
                                 : t.lidar_hits == 0 ? marble_t::SOURCE_CAMERA
                                                     : marble_t::SOURCE_LIDAR;
      fused.marbles.push_back(toMessage(t.id, t.position, pose, t.radius, t.confidence, source));
    }
    fused.nmarbles = static_cast<int>(fused.marbles.size());
    node_.publish("MARBLES", fused);

    if (scan.utime - last_map_utime_ >= 1000000 || last_map_utime_ < 0 ||
        scan.utime < last_map_utime_) {
      publishMap(scan.utime);
      last_map_utime_ = scan.utime;
    }
    node_.setLastTick(tick);
    node_.setSimTime(scan.utime);
    node_.ledger().answered("SCAN", tick);
    node_.endTick();  // a tick's compute: its frame (fused first), its scan, the map
  }

  void publishMap(std::int64_t utime) {
    const OccupancyMap& map = pipeline_.map();
    occupancy_grid_t msg;
    msg.utime = utime;
    msg.width = map.width();
    msg.height = map.height();
    msg.resolution = static_cast<float>(map.config().resolution);
    msg.origin_x = map.config().origin.x();
    msg.origin_y = map.config().origin.y();
    msg.cells = map.toPercent();
    msg.ncells = static_cast<int>(msg.cells.size());
    node_.publish("MAP", msg);
  }

  using Key = std::pair<std::int64_t, std::int64_t>;  // (stream, tick), see SensorPairing
  LcmNode& node_;
  std::string pose_channel_;
  Pipeline pipeline_;
  SensorPairing pairing_;
  std::map<Key, perception::Scan> scans_;
  std::map<Key, image_t> frames_;
  DropCounts drops_;
  std::int64_t last_map_utime_ = -1;
  bool realtime_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "marblebot-perception: lidar lines and marbles, camera marbles, the fused marble list "
      "and the occupancy map.\nSubscribes SCAN, CAMERA, the pose channel (POSE_TRUTH until "
      "localisation exists) and MARBLE_EVENT; publishes LINES, MARBLES_LIDAR, MARBLES_CAMERA, "
      "MARBLES (per scan tick) and MAP (1 Hz of simulation time)."};
  std::string url, config_path, map_out, pose_channel = "POSE_TRUTH", world_path, algorithm;
  double noise = -1.0;
  bool realtime = false;
  marblebot::addLcmUrlOption(app, url);
  app.add_option("--config", config_path, "YAML parameters (see perception/perception.yaml)")
      ->check(CLI::ExistingFile);
  app.add_option("--map-out", map_out,
                 "on exit write the occupancy map as <STEM>.png + <STEM>.yaml (map_server)");
  app.add_option("--pose-channel", pose_channel, "pose source channel (default POSE_TRUTH)");
  app.add_option("--world", world_path,
                 "size the occupancy map to this world's extent (its map only is read)")
      ->check(CLI::ExistingFile);
  app.add_option("--algorithm", algorithm, "line extraction: incremental or split_and_merge")
      ->check(CLI::IsMember({"incremental", "split_and_merge"}));
  app.add_option("--lidar-noise", noise,
                 "fixed lidar range noise sigma, m (default: estimated from each sweep)");
  app.add_flag("--realtime", realtime,
               "realtime: process only the newest scan and frame waiting, count the others as "
               "skipped (default: every one, in order, as lockstep needs)");
  return marblebot::runMain("marblebot-perception", app, argc, argv, [&] {
    PipelineConfig config =
        config_path.empty() ? PipelineConfig{} : loadPipelineConfig(config_path);
    if (!algorithm.empty()) config.line_algorithm = *parseAlgorithm(algorithm);
    if (noise >= 0) config.noise = NoiseConfig{.estimate = false, .fixed_sigma = noise};
    if (!world_path.empty()) {
      const World world = loadWorld(world_path);
      config.map.origin = world.grid.origin();
      config.map.width =
          static_cast<int>(std::ceil(world.grid.widthMetres() / config.map.resolution));
      config.map.height =
          static_cast<int>(std::ceil(world.grid.heightMetres() / config.map.resolution));
    }
    LcmNode node("marblebot-perception", resolveLcmUrl(url));
    PerceptionNode perception(&node, config, pose_channel, realtime);
    node.watchSim();
    logInfo("running: lines by ", algorithmName(config.line_algorithm), ", pose from ",
            pose_channel, ", map ", config.map.width, "x", config.map.height, " cells");
    while (node.spinOnce(100)) {
      if (!realtime) continue;
      node.drain();
      perception.actOnNewest();
    }
    node.publishHeartbeat();  // the final counts
    std::cout << node.summaryJson() << std::endl;
    const std::string drops = perception.drops().summary();
    logInfo(
        "stopping: ", node.counters().messages_in, " messages in, ", node.counters().decode_errors,
        " undecodable, dropped: ", drops.empty() ? "none" : drops, "; ", node.ledger().summary());
    if (!map_out.empty()) {
      perception.pipeline().map().write(map_out);
      logInfo("map written to ", map_out, ".png and ", map_out, ".yaml");
    }
    return marblebot::kExitOk;
  });
}
