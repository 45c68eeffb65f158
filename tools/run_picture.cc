// marblebot-run-picture: draws a recorded run (an lcm-logger file) over its world: the
// true path (POSE_TRUTH) from green to red, and where marbles were collected
// (MARBLE_EVENT). marblebot-viewer (tools/viewer/) draws everything else; both share
// common/world_picture.
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <iostream>
#include <lcm/lcm-cpp.hpp>
#include <marblebot/marble_event_t.hpp>
#include <marblebot/pose2d_t.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "common/cli.h"
#include "common/input_error.h"
#include "common/world.h"
#include "common/world_picture.h"

namespace {

using namespace marblebot;

struct Recorded {
  std::vector<Vec2> path;
  std::vector<Vec2> collected;
  int undecodable = 0;
};

template <class Msg>
bool decode(const lcm::LogEvent& event, Msg* msg) {
  return msg->decode(event.data, 0, event.datalen) >= 0;
}

Recorded readLog(const std::string& path) {
  lcm::LogFile log(path, "r");
  if (!log.good()) throw InputError(path, "", "cannot open the LCM log");
  Recorded run;
  while (const lcm::LogEvent* event = log.readNextEvent()) {
    if (event->channel == "POSE_TRUTH") {
      pose2d_t pose{};
      if (!decode(*event, &pose)) {
        ++run.undecodable;
        continue;
      }
      if (run.path.empty() || (run.path.back() - Vec2(pose.x, pose.y)).norm() > 0.05) {
        run.path.emplace_back(pose.x, pose.y);
      }
    } else if (event->channel == "MARBLE_EVENT") {
      marble_event_t marble{};
      if (!decode(*event, &marble)) {
        ++run.undecodable;
        continue;
      }
      if (marble.collected) run.collected.emplace_back(marble.x, marble.y);
    }
  }
  return run;
}

cv::Mat draw(const World& world, const Recorded& run) {
  cv::Mat picture = drawWorld(world, 1400);
  drawTrail(world, picture, run.path);
  const int marble_px = marblePixels(world, picture);
  for (const Vec2& m : run.collected) {
    cv::circle(picture, pictureAt(world, picture, m), marble_px, cv::Scalar(204, 0, 0), 2,
               cv::LINE_AA);
  }
  return picture;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Draw a recorded run (lcm-logger file) over its world: path and collected marbles."};
  std::string log_path, world_path, out;
  app.add_option("log", log_path, "the run's lcm-logger file")->required();
  app.add_option("--world", world_path, "the world the run was in")->required();
  app.add_option("--out", out, "PNG to write")->required();
  return runMain("marblebot-run-picture", app, argc, argv, [&] {
    const World world = loadWorld(world_path);
    const Recorded run = readLog(log_path);
    if (run.path.empty()) throw InputError(log_path, "POSE_TRUTH", "no poses in the log");
    if (!cv::imwrite(out, draw(world, run))) throw std::runtime_error("cannot write " + out);
    std::cerr << "marblebot-run-picture: " << run.path.size() << " poses, " << run.collected.size()
              << " marbles collected" << (run.undecodable ? ", some messages undecodable" : "")
              << " -> " << out << '\n';
    return kExitOk;
  });
}
