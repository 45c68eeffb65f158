// viewer_check LOG --world W --summary PNG [--video FILE --step S]: checks what
// marblebot-viewer drew from LOG against the log itself. The summary must show the map
// (wall cells dark, room cells light where the world has them) and the robot's trail
// where POSE_TRUTH says the robot was, and nowhere else; the video (an MP4, or the PNG
// sequence of the fallback) must decode frame by frame and hold one frame per S
// simulated seconds from the first pose to the last. Exit 0 when all holds, 1 otherwise.
#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <lcm/lcm-cpp.hpp>
#include <marblebot/pose2d_t.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <vector>

#include "common/world.h"
#include "tools/viewer/draw.h"

namespace {

using namespace marblebot;

struct Poses {
  std::vector<Vec2> points;
  std::int64_t first = -1, last = -1;
};

Poses readPoses(const std::string& path) {
  lcm::LogFile log(path, "r");
  Poses p;
  while (const lcm::LogEvent* e = log.readNextEvent()) {
    if (e->channel != "POSE_TRUTH") continue;
    pose2d_t m{};
    if (m.decode(e->data, 0, e->datalen) < 0) continue;
    p.points.emplace_back(m.x, m.y);
    if (p.first < 0) p.first = m.utime;
    p.last = std::max(p.last, m.utime);
  }
  return p;
}

bool isTrail(const cv::Vec3b& c) { return c[0] < 90 && std::max(c[1], c[2]) > 120; }
bool isDark(const cv::Vec3b& c) { return c[0] < 80 && c[1] < 80 && c[2] < 80; }

int failures = 0;
void expect(bool ok, const std::string& what) {
  std::cout << (ok ? "ok: " : "FAIL: ") << what << '\n';
  if (!ok) ++failures;
}

void checkSummary(const cv::Mat& png, const World& world, const Poses& poses) {
  const auto painter = viewer::Painter::forWorld(world);
  expect(png.size() == painter.frameSize(), "summary size is the viewer's frame size");
  if (png.size() != painter.frameSize()) return;
  const cv::Mat map = png(painter.mapArea());
  const viewer::MapView& view = painter.view();
  const double near_px = 0.6 * view.px_per_m + 3;  // the trail's width, the start arrow
  auto nearTrail = [&](const cv::Point& px) {
    for (const Vec2& p : poses.points) {
      const cv::Point q = view.at(p);
      if (std::hypot(q.x - px.x, q.y - px.y) <= near_px) return true;
    }
    return false;
  };
  // drawWorld's start arrow is red too: max(1 m, 3 % of the world) long from the start.
  const double arrow_m =
      std::max(1.0, 0.03 * std::max(world.grid.widthMetres(), world.grid.heightMetres()));
  auto nearStartArrow = [&](const cv::Point& px) {
    const cv::Point s = view.at(world.robot_start.position());
    return std::hypot(s.x - px.x, s.y - px.y) <= 1.15 * arrow_m * view.px_per_m + 3;
  };
  // The map: every wall cell away from the trail is dark, and most room cells light.
  int walls = 0, dark_walls = 0, free_cells = 0, light_free = 0;
  for (int row = 0; row < world.grid.height(); row += 2) {
    for (int col = 0; col < world.grid.width(); col += 2) {
      const cv::Point px = view.at(world.grid.pixelCentre(Pixel{col, row}));
      if (!cv::Rect(0, 0, map.cols, map.rows).contains(px) || nearTrail(px)) continue;
      const cv::Vec3b c = map.at<cv::Vec3b>(px);
      if (world.grid.at(Pixel{col, row}) == Cell::kOccupied) {
        ++walls;
        dark_walls += isDark(c);
      } else if (world.grid.at(Pixel{col, row}) == Cell::kFree) {
        ++free_cells;
        light_free += std::min({c[0], c[1], c[2]}) > 150;
      }
    }
  }
  expect(walls > 0 && dark_walls >= 0.98 * walls,
         "walls dark: " + std::to_string(dark_walls) + " of " + std::to_string(walls));
  expect(free_cells > 0 && light_free >= 0.9 * free_cells,
         "rooms light: " + std::to_string(light_free) + " of " + std::to_string(free_cells));
  // The trail: at the poses of the log, and (almost) nowhere else.
  int on = 0;
  for (const Vec2& p : poses.points) {
    const cv::Point q = view.at(p);
    bool found = false;
    for (int dy = -1; dy <= 1 && !found; ++dy) {
      for (int dx = -1; dx <= 1 && !found; ++dx) {
        const cv::Point r = q + cv::Point(dx, dy);
        found = cv::Rect(0, 0, map.cols, map.rows).contains(r) && isTrail(map.at<cv::Vec3b>(r));
      }
    }
    on += found;
  }
  const auto n = static_cast<int>(poses.points.size());
  expect(n > 0 && on >= 0.95 * n,
         "trail at the logged poses: " + std::to_string(on) + " of " + std::to_string(n));
  int trail_px = 0, stray = 0;
  for (int y = 0; y < map.rows; ++y) {
    for (int x = 0; x < map.cols; ++x) {
      if (!isTrail(map.at<cv::Vec3b>(y, x))) continue;
      ++trail_px;
      stray += !nearTrail({x, y}) && !nearStartArrow({x, y});
    }
  }
  expect(trail_px > 0 && stray <= 0.02 * trail_px,
         "trail pixels away from every pose: " + std::to_string(stray) + " of " +
             std::to_string(trail_px));
}

int countFrames(const std::string& video, cv::Size size) {
  int n = 0;
  if (std::filesystem::is_directory(video)) {  // the PNG sequence of the fallback
    for (;; ++n) {
      char name[32];
      std::snprintf(name, sizeof name, "/frame_%06d.png", n);
      if (!std::filesystem::exists(video + name)) break;
      const cv::Mat f = cv::imread(video + name);
      if (f.empty()) return -1;
      if (f.size() != size) return -1;
    }
    return n;
  }
  cv::VideoCapture in(video);
  if (!in.isOpened()) return -1;
  for (cv::Mat f; in.read(f); ++n) {
    if (f.size() != size) return -1;
  }
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Check marblebot-viewer's summary PNG and video against the log."};
  std::string log, world_path, summary, video;
  double step = 0;
  app.add_option("log", log)->required()->check(CLI::ExistingFile);
  app.add_option("--world", world_path)->required()->check(CLI::ExistingFile);
  app.add_option("--summary", summary)->required()->check(CLI::ExistingFile);
  app.add_option("--video", video);
  app.add_option("--step", step, "simulated seconds per video frame");
  CLI11_PARSE(app, argc, argv);
  const World world = loadWorld(world_path);
  const Poses poses = readPoses(log);
  expect(poses.points.size() > 10, std::to_string(poses.points.size()) + " poses in the log");
  checkSummary(cv::imread(summary), world, poses);
  if (!video.empty()) {
    const auto expected =
        static_cast<int>(std::floor((poses.last - poses.first) * 1e-6 / step + 1e-9)) + 1;
    const int frames = countFrames(video, viewer::Painter::forWorld(world).frameSize());
    expect(frames == expected, video + ": " + std::to_string(frames) + " frames decoded, " +
                                   std::to_string(expected) + " expected");
  }
  return failures == 0 ? 0 : 1;
}
