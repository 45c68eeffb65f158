// marblebot-perception: the LCM wrapper around perception::Pipeline.
// SCAN + POSE → LINES, MARBLES_LIDAR, MARBLES (every scan, tagged with its tick);
// CAMERA + POSE → MARBLES_CAMERA; MARBLE_EVENT removes collected marbles; MAP at 1 Hz of
// simulation time; the map is written as PNG + YAML on exit with --map-out.
#include <CLI/CLI.hpp>
#include <deque>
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
#include "common/scan_message.h"
#include "common/world.h"
#include "perception/pipeline.h"

namespace {

using namespace marblebot;
using namespace marblebot::perception;

CameraFrame toFrame(const image_t& msg) {
  CameraFrame f;
  f.width = msg.width;
  f.height = msg.height;
  f.row_stride = msg.row_stride;
  f.fx = msg.fx;
  f.fy = msg.fy;
  f.cx = msg.cx;
  f.cy = msg.cy;
  f.mount_x = msg.mount_x;
  f.mount_height = msg.mount_height;
  f.rgb = reinterpret_cast<const std::uint8_t*>(msg.data.data());
  return f;
}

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

class PerceptionNode {
 public:
  PerceptionNode(LcmNode* node, PipelineConfig config, std::string pose_channel)
      : node_(*node), pipeline_(std::move(config)) {
    node_.subscribe<pose2d_t>(pose_channel, [this](const pose2d_t& m) { onPose(m); });
    node_.subscribe<laser_scan_t>("SCAN", [this](const laser_scan_t& m) { onScan(m); });
    node_.subscribe<image_t>("CAMERA", [this](const image_t& m) { onImage(m); });
    node_.subscribe<marble_event_t>("MARBLE_EVENT",
                                    [this](const marble_event_t& m) { onEvent(m); });
  }

  const Pipeline& pipeline() const { return pipeline_; }

 private:
  // Bad input is counted and dropped; the first of each kind and every 100th are logged.
  void drop(const std::string& channel, const std::string& why) {
    node_.countDropped();
    drops_.try_emplace(channel, 1, 100).first->second.warn("dropped ", channel, ": ", why);
  }

  void onPose(const pose2d_t& m) {
    if (!std::isfinite(m.x) || !std::isfinite(m.y) || !std::isfinite(m.theta)) {
      drop("POSE", "x/y/theta: not finite");
      return;
    }
    poses_[m.tick] = Pose2D{m.x, m.y, m.theta};
    while (poses_.size() > 200) poses_.erase(poses_.begin());
    processReady();
  }

  void onScan(const laser_scan_t& m) {
    perception::Scan scan = fromMessage(m);
    if (m.nranges != static_cast<int>(m.ranges.size())) {
      drop("SCAN", "nranges: does not match the ranges");
      return;
    }
    if (auto why = checkScan(scan, pipeline_.config().expected_beams)) {
      drop("SCAN", *why);
      return;
    }
    scans_.push_back({m.tick, m.utime, std::move(scan)});
    processReady();
  }

  void onImage(const image_t& m) {
    const CameraFrame f = toFrame(m);
    const auto& c = pipeline_.config();
    if (m.size != static_cast<int>(m.data.size())) {
      drop("CAMERA", "size: does not match the data");
      return;
    }
    if (auto why =
            checkFrame(f, m.pixel_format, m.data.size(), c.expected_width, c.expected_height)) {
      drop("CAMERA", *why);
      return;
    }
    frames_.push_back(m);
    processReady();
  }

  void onEvent(const marble_event_t& m) {
    if (m.collected && pipeline_.fusion().markCollected(Vec2(m.x, m.y))) {
      logInfo("marble collected at (", m.x, ", ", m.y, "): removed from MARBLES");
    }
  }

  // The pose of `tick`, or the latest earlier one once a newer pose shows it will not come.
  std::optional<Pose2D> poseAt(std::int64_t tick) const {
    const auto it = poses_.find(tick);
    if (it != poses_.end()) return it->second;
    if (poses_.empty() || poses_.rbegin()->first < tick) return std::nullopt;
    auto before = poses_.upper_bound(tick);
    if (before == poses_.begin()) return poses_.begin()->second;
    return std::prev(before)->second;
  }

  void processReady() {
    while (!scans_.empty()) {
      auto pose = poseAt(scans_.front().tick);
      if (!pose) {
        if (scans_.size() <= 5) break;
        drop("SCAN", "no pose for tick " + std::to_string(scans_.front().tick));
        scans_.pop_front();
        continue;
      }
      PendingScan s = std::move(scans_.front());
      scans_.pop_front();
      handleScan(s, *pose);
    }
    // Frames of ticks already answered (or with their pose known) go now.
    while (!frames_.empty()) {
      const image_t& f = frames_.front();
      auto pose = poseAt(f.tick);
      if (!pose || f.tick > last_tick_) {
        if (frames_.size() <= 5) break;
        drop("CAMERA", "no scan/pose for tick " + std::to_string(f.tick));
        frames_.pop_front();
        continue;
      }
      handleFrame(f, *pose);
      frames_.pop_front();
    }
  }

  void handleFrame(const image_t& m, const Pose2D& pose) {
    const auto marbles = pipeline_.processFrame(m.tick, toFrame(m), pose);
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
  }

  struct PendingScan {
    std::int64_t tick;
    std::int64_t utime;
    perception::Scan scan;
  };

  void handleScan(const PendingScan& s, const Pose2D& pose) {
    last_tick_ = s.tick;
    // The camera frame of this tick, when it came first, is fused before MARBLES goes out.
    while (!frames_.empty() && frames_.front().tick <= s.tick) {
      if (auto p = poseAt(frames_.front().tick)) handleFrame(frames_.front(), *p);
      frames_.pop_front();
    }
    const ScanResult result = pipeline_.processScan(s.tick, s.scan, pose);
    line_list_t lines;
    lines.utime = s.utime;
    lines.tick = s.tick;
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
    lidar.utime = s.utime;
    lidar.tick = s.tick;
    for (std::size_t i = 0; i < result.marbles.size(); ++i) {
      const LidarMarble& m = result.marbles[i];
      lidar.marbles.push_back(toMessage(static_cast<int>(i), m.world, pose, m.sphere_radius, 1.0,
                                        marble_t::SOURCE_LIDAR));
    }
    lidar.nmarbles = static_cast<int>(lidar.marbles.size());
    node_.publish("MARBLES_LIDAR", lidar);

    marble_list_t fused;
    fused.utime = s.utime;
    fused.tick = s.tick;
    for (const MarbleTrack& t : pipeline_.fusion().confirmed()) {
      fused.marbles.push_back(
          toMessage(t.id, t.position, pose, t.radius, t.confidence, marble_t::SOURCE_FUSED));
    }
    fused.nmarbles = static_cast<int>(fused.marbles.size());
    node_.publish("MARBLES", fused);

    if (s.utime - last_map_utime_ >= 1000000 || last_map_utime_ < 0) {
      publishMap(s.utime);
      last_map_utime_ = s.utime;
    }
    node_.setLastTick(s.tick);
    node_.setSimTime(s.utime);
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

  LcmNode& node_;
  Pipeline pipeline_;
  std::map<std::int64_t, Pose2D> poses_;
  std::deque<PendingScan> scans_;
  std::deque<image_t> frames_;
  std::map<std::string, LogLimit> drops_;  // the first of each channel and every 100th
  std::int64_t last_tick_ = -1;
  std::int64_t last_map_utime_ = -1;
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
  app.add_option("--lidar-noise", noise, "expected lidar range noise sigma, m (tolerances)");
  return marblebot::runMain("marblebot-perception", app, argc, argv, [&] {
    PipelineConfig config =
        config_path.empty() ? PipelineConfig{} : loadPipelineConfig(config_path);
    if (!algorithm.empty()) config.line_algorithm = *parseAlgorithm(algorithm);
    if (noise >= 0) config.lines.noise_sigma = config.lidar.noise_sigma = noise;
    if (!world_path.empty()) {
      const World world = loadWorld(world_path);
      config.map.origin = world.grid.origin();
      config.map.width =
          static_cast<int>(std::ceil(world.grid.widthMetres() / config.map.resolution));
      config.map.height =
          static_cast<int>(std::ceil(world.grid.heightMetres() / config.map.resolution));
    }
    LcmNode node("marblebot-perception", resolveLcmUrl(url));
    PerceptionNode perception(&node, config, pose_channel);
    logInfo("running: lines by ", algorithmName(config.line_algorithm), ", pose from ",
            pose_channel, ", map ", config.map.width, "x", config.map.height, " cells");
    node.spin();
    if (!map_out.empty()) {
      perception.pipeline().map().write(map_out);
      logInfo("map written to ", map_out, ".png and ", map_out, ".yaml");
    }
    return marblebot::kExitOk;
  });
}
