// marblebot-viewer: watches a run, live on LCM or from a recorded log (through LcmNode's
// file:// transport, so the same subscriptions serve both), and draws the map, rooms,
// robot and trail, lidar rays, LINES, marbles by source, PATH, GOAL, the room plan, the
// camera and a status line. With a DISPLAY it opens a window; it writes PNG snapshots
// every N simulated seconds, an MP4 and an end-of-run summary PNG when asked. Frames are
// taken on simulation time, so a log gives the same video every time. See docs/viewer.md.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "common/cli.h"
#include "common/lcm_node.h"
#include "common/log.h"
#include "common/world.h"
#include "tools/viewer/draw.h"
#include "tools/viewer/scene.h"
#include "tools/viewer/video.h"

namespace {

using namespace marblebot;
using namespace marblebot::viewer;

struct Options {
  std::string url, log, world, summary, video, snapshots, codecs = "avc1,mp4v";
  double speed = 1.0;          // simulated seconds per second of video (and of a window)
  double fps = 10.0;           // of the video
  double snapshot_every = 10;  // simulated seconds
  bool headless = false;
};

std::vector<std::string> splitCommas(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  return out;
}

// The frames taken at fixed steps of simulation time from the first pose on: a step
// passed over (a tick longer than the step) repeats the frame, so the video keeps time.
class Clock {
 public:
  explicit Clock(double step_s) : step_us_(static_cast<std::int64_t>(std::llround(step_s * 1e6))) {}
  // How many steps `utime` has reached since the last call.
  int due(std::int64_t first_utime, std::int64_t utime) {
    if (first_utime < 0 || step_us_ <= 0) return 0;
    if (next_ < 0) next_ = first_utime;
    int n = 0;
    while (next_ <= utime) {
      ++n;
      next_ += step_us_;
    }
    return n;
  }

 private:
  std::int64_t step_us_;
  std::int64_t next_ = -1;
};

class Viewer {
 public:
  Viewer(const Options& o, LcmNode* node) : o_(o), node_(*node) {
    if (!o.world.empty()) world_ = loadWorld(o.world);
    window_ = !o.headless && std::getenv("DISPLAY") != nullptr && *std::getenv("DISPLAY") != 0;
    subscribe();
    // Said once subscribed: from here on nothing sent is missed (a script can wait for it).
    logInfo(node->readsLog() ? "reading " + o.log : "listening", window_ ? ", in a window" : "");
  }

  int run() {
    const auto wall_start = std::chrono::steady_clock::now();
    while (node_.spinOnce(window_ ? 20 : 100)) {
      afterMessage();
      if (window_) pace(wall_start);
      if (quit_) break;
    }
    finish();
    return kExitOk;
  }

 private:
  template <class Msg>
  void on(const std::string& channel, void (SceneBuilder::*fold)(const Msg&)) {
    node_.subscribe<Msg>(channel, [this, fold](const Msg& m) { (builder_.*fold)(m); });
  }

  void subscribe() {
    on<pose2d_t>("POSE_TRUTH", &SceneBuilder::onPose);
    on<laser_scan_t>("SCAN", &SceneBuilder::onScan);
    on<line_list_t>("LINES", &SceneBuilder::onLines);
    on<marble_event_t>("MARBLE_EVENT", &SceneBuilder::onMarbleEvent);
    on<path_t>("PATH", &SceneBuilder::onPath);
    on<nav_goal_t>("GOAL", &SceneBuilder::onGoal);
    on<room_plan_t>("ROOM_PLAN", &SceneBuilder::onPlan);
    on<mission_status_t>("MISSION", &SceneBuilder::onMission);
    on<sim_status_t>("SIM_STATUS", &SceneBuilder::onSimStatus);
    on<image_t>("CAMERA", &SceneBuilder::onCamera);
    on<occupancy_grid_t>("MAP", &SceneBuilder::onMap);
    const std::pair<const char*, int> marbles[] = {{"MARBLES_LIDAR", marble_t::SOURCE_LIDAR},
                                                   {"MARBLES_CAMERA", marble_t::SOURCE_CAMERA},
                                                   {"MARBLES", marble_t::SOURCE_FUSED}};
    for (const auto& [channel, source] : marbles) {
      node_.subscribe<marble_list_t>(
          channel, [this, s = source](const marble_list_t& m) { builder_.onMarbles(m, s); });
    }
  }

  // The painter needs the map: the world's at once, perception's MAP once one came.
  Painter* painter() {
    if (!painter_) {
      if (world_) {
        painter_ = std::make_unique<Painter>(Painter::forWorld(*world_));
      } else if (builder_.scene().map) {
        painter_ = std::make_unique<Painter>(Painter::forMap(*builder_.scene().map));
      }
    }
    return painter_.get();
  }

  void afterMessage() {
    const Scene& s = builder_.scene();
    if (s.sim_utime < 0 || painter() == nullptr) return;
    if (!o_.video.empty()) {
      const int n = video_clock_.due(s.first_utime, s.sim_utime);
      if (n > 0) {
        if (!video_) {
          video_ = std::make_unique<VideoOut>(o_.video, painter_->frameSize(), o_.fps,
                                              splitCommas(o_.codecs));
        }
        const cv::Mat f = painter_->frame(s);
        for (int i = 0; i < n; ++i) video_->write(f);
      }
    }
    if (!o_.snapshots.empty() && snapshot_clock_.due(s.first_utime, s.sim_utime) > 0) {
      std::ostringstream name;
      name << o_.snapshots << "/snapshot_" << std::setw(7) << std::setfill('0')
           << std::llround(static_cast<double>(s.sim_utime) * 1e-6) << "s.png";
      writePng(name.str(), painter_->frame(s));
      ++snapshots_;
    }
  }

  // A window shows the run at --speed times simulation time (a log would flash by).
  void pace(std::chrono::steady_clock::time_point wall_start) {
    const Scene& s = builder_.scene();
    const auto now = std::chrono::steady_clock::now();
    if (node_.readsLog() && s.first_utime >= 0 && o_.speed > 0) {
      const double sim_s = static_cast<double>(s.sim_utime - s.first_utime) * 1e-6;
      const auto due = wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        std::chrono::duration<double>(sim_s / o_.speed));
      if (due > now) std::this_thread::sleep_until(due);
    }
    if (now - last_show_ < std::chrono::milliseconds(50) || painter() == nullptr) return;
    last_show_ = now;
    cv::imshow("marblebot-viewer", painter_->frame(s));
    const int key = cv::waitKey(1);
    if (key == 'q' || key == 27) quit_ = true;
  }

  void writePng(const std::string& path, const cv::Mat& image) {
    if (!cv::imwrite(path, image)) throw std::runtime_error("cannot write " + path);
  }

  void finish() {
    const Scene& s = builder_.scene();
    if (video_) {
      video_->close();
      logInfo("video: ", video_->frames(), " frames at ", o_.fps, " fps, ", o_.speed,
              "x simulation time -> ", video_->describe());
    }
    if (!o_.snapshots.empty()) logInfo(snapshots_, " snapshots in ", o_.snapshots);
    if (!o_.summary.empty()) {
      if (painter() == nullptr) {
        throw std::runtime_error("no summary: no --world and no MAP message to draw on");
      }
      writePng(o_.summary, painter_->summary(s));
      logInfo("summary -> ", o_.summary);
    }
    // One line for scripts and tests: what was drawn from what.
    std::cout << "{\"messages\":" << s.messages << ",\"poses_first_utime\":" << s.first_utime
              << ",\"poses_last_utime\":" << s.sim_utime << ",\"trail_points\":" << s.trail.size()
              << ",\"marbles_collected\":" << s.finds.size()
              << ",\"video_frames\":" << (video_ ? video_->frames() : 0)
              << ",\"video_sequence\":" << (video_ && video_->isSequence() ? "true" : "false")
              << ",\"snapshots\":" << snapshots_ << "}" << std::endl;
    logInfo("done: ", statusLine(s), ", ", node_.counters().messages_in, " messages, ",
            node_.counters().decode_errors, " undecodable");
  }

  const Options& o_;
  LcmNode& node_;
  std::optional<World> world_;
  SceneBuilder builder_;
  std::unique_ptr<Painter> painter_;
  std::unique_ptr<VideoOut> video_;
  Clock video_clock_{o_.speed / o_.fps};
  Clock snapshot_clock_{o_.snapshot_every};
  int snapshots_ = 0;
  bool window_ = false;
  bool quit_ = false;
  std::chrono::steady_clock::time_point last_show_{};
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "marblebot-viewer: watch a run live on LCM, or a recorded log (--log), in a window (with "
      "a DISPLAY) and/or as PNG snapshots, an MP4 and a summary PNG. See docs/viewer.md."};
  Options o;
  addLcmUrlOption(app, o.url);
  app.add_option("--log", o.log, "read this lcm-logger file (as fast as it draws) instead of LCM")
      ->check(CLI::ExistingFile);
  app.add_option("--world", o.world,
                 "the run's world: walls and tinted, labelled rooms (else perception's MAP)")
      ->check(CLI::ExistingFile);
  app.add_option("--summary", o.summary, "at the end write the summary PNG here");
  app.add_option("--video", o.video, "write the run as a video here (MP4)");
  app.add_option("--codec", o.codecs,
                 "video codecs (FourCC) tried in order; 'png' writes a PNG sequence")
      ->capture_default_str();
  app.add_option("--fps", o.fps, "video frames per second")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--speed", o.speed,
                 "simulated seconds per second of video and of a window showing a log")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--snapshots", o.snapshots, "write a PNG every --snapshot-every s into DIR");
  app.add_option("--snapshot-every", o.snapshot_every, "simulated seconds between snapshots")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--headless", o.headless, "no window even with a DISPLAY");
  return runMain("marblebot-viewer", app, argc, argv, [&] {
    if (!o.snapshots.empty()) std::filesystem::create_directories(o.snapshots);
    const bool display = std::getenv("DISPLAY") != nullptr && *std::getenv("DISPLAY") != 0;
    if ((o.headless || !display) && o.summary.empty() && o.video.empty() && o.snapshots.empty()) {
      o.summary = "viewer-summary.png";
      logInfo("no DISPLAY and no output asked for: the summary goes to ", o.summary);
    }
    LcmNode node("marblebot-viewer", o.log.empty() ? resolveLcmUrl(o.url) : "file://" + o.log);
    Viewer viewer(o, &node);
    return viewer.run();
  });
}
