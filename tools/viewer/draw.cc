#include "tools/viewer/draw.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>

#include "common/world_picture.h"

namespace marblebot::viewer {
namespace {

// BGR colours of the layers (and of the legend).
const cv::Scalar kRay(170, 170, 255);
const cv::Scalar kLine(255, 110, 0);
const cv::Scalar kLidar(0, 170, 0);
const cv::Scalar kCamera(0, 140, 255);
const cv::Scalar kFused(200, 0, 200);
const cv::Scalar kCollected(204, 0, 0);
const cv::Scalar kPath(160, 0, 110);
const cv::Scalar kGoal(0, 0, 230);
const cv::Scalar kRobot(40, 40, 40);
const cv::Scalar kText(30, 30, 30);
const double kRobotRadius = 0.25;  // m, drawn (the Pioneer-like body)

// A colour faded towards white by confidence (0 = white, 1 = the colour).
cv::Scalar byConfidence(const cv::Scalar& c, double confidence) {
  const double f = std::clamp(confidence, 0.15, 1.0);
  return {255 - (255 - c[0]) * f, 255 - (255 - c[1]) * f, 255 - (255 - c[2]) * f};
}

void text(cv::Mat& m, const std::string& s, cv::Point at, double scale = 0.5,
          const cv::Scalar& colour = kText, int thickness = 1) {
  cv::putText(m, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, thickness, cv::LINE_AA);
}

std::string seconds(std::int64_t utime) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << static_cast<double>(utime) * 1e-6 << " s";
  return out.str();
}

std::string joined(const std::vector<int>& v) {
  std::string s;
  for (int x : v) s += (s.empty() ? "" : " ") + std::to_string(x);
  return s.empty() ? "-" : s;
}

// Legend rows from `y` down; returns the next free row.
int legend(cv::Mat& panel, int y) {
  const std::pair<const char*, cv::Scalar> rows[] = {{"lidar rays", kRay},
                                                     {"LINES", kLine},
                                                     {"marbles: lidar", kLidar},
                                                     {"marbles: camera", kCamera},
                                                     {"marbles: fused", kFused},
                                                     {"collected", kCollected},
                                                     {"PATH", kPath},
                                                     {"GOAL", kGoal}};
  for (const auto& [name, colour] : rows) {
    cv::circle(panel, {18, y - 5}, 6, colour, cv::FILLED, cv::LINE_AA);
    text(panel, name, {32, y}, 0.45);
    y += 20;
  }
  return y;
}

void cameraInset(cv::Mat& panel, const image_t& frame, int y) {
  if (frame.pixel_format != image_t::PIXEL_FORMAT_RGB8 || frame.width <= 0 || frame.height <= 0 ||
      frame.row_stride < 3 * frame.width ||
      static_cast<long>(frame.data.size()) < static_cast<long>(frame.row_stride) * frame.height) {
    return;  // not a frame this viewer can show; the counters of the sender tell why
  }
  const cv::Mat rgb(frame.height, frame.width, CV_8UC3, const_cast<uint8_t*>(frame.data.data()),
                    static_cast<std::size_t>(frame.row_stride));
  const int w = panel.cols - 20;
  const int h = std::max(1, w * frame.height / frame.width);
  cv::Mat bgr, small;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  cv::resize(bgr, small, {w, h}, 0, 0, cv::INTER_AREA);
  if (y + h <= panel.rows) small.copyTo(panel(cv::Rect(10, y, w, h)));
}

}  // namespace

cv::Point MapView::at(const Vec2& p) const {
  return {static_cast<int>(std::lround((p.x() - origin.x()) * px_per_m)),
          static_cast<int>(std::lround(rows - (p.y() - origin.y()) * px_per_m))};
}

Painter Painter::forWorld(const World& world, int map_width) {
  cv::Mat base = drawWorld(world, map_width);
  const MapView view{world.grid.origin(), base.cols / world.grid.widthMetres(), base.rows};
  return Painter(std::move(base), view, world.marbles.radius);
}

Painter Painter::forMap(const occupancy_grid_t& map, int map_width) {
  cv::Mat cells(std::max(1, map.height), std::max(1, map.width), CV_8UC3,
                cv::Scalar(150, 150, 150));
  for (int row = 0; row < map.height; ++row) {
    for (int col = 0; col < map.width; ++col) {
      const std::size_t i = static_cast<std::size_t>(row) * map.width + col;
      if (i >= map.cells.size()) break;
      const int occ = map.cells[i];
      if (occ < 0) continue;
      const auto grey = static_cast<uchar>(255 - std::min(occ, 100) * 225 / 100);
      // Row 0 of the grid is at origin_y (south), the bottom row of the picture.
      cells.at<cv::Vec3b>(map.height - 1 - row, col) = cv::Vec3b(grey, grey, grey);
    }
  }
  const int scale = std::max(1, map_width / std::max(1, map.width));
  cv::Mat base;
  cv::resize(cells, base, cv::Size(), scale, scale, cv::INTER_NEAREST);
  const MapView view{Vec2(map.origin_x, map.origin_y), scale / static_cast<double>(map.resolution),
                     base.rows};
  return Painter(std::move(base), view, 0.5);
}

cv::Size Painter::frameSize() const {
  return {base_.cols + kPanelWidth, kBarHeight + std::max(base_.rows, kMinMapHeight)};
}

int Painter::pixels(double metres) const {
  return std::max(1, static_cast<int>(std::lround(metres * view_.px_per_m)));
}

cv::Mat Painter::canvas() const {
  cv::Mat out(frameSize(), CV_8UC3, cv::Scalar(245, 245, 245));
  base_.copyTo(out(mapArea()));
  cv::rectangle(out, cv::Rect(0, 0, out.cols, kBarHeight), cv::Scalar(60, 60, 60), cv::FILLED);
  return out;
}

void Painter::drawLive(cv::Mat& map, const Scene& s) const {
  const auto at = [&](const Vec2& p) { return view_.at(p); };
  drawTrail(map, s.trail, at, 2);
  for (const Segment& r : s.rays) cv::line(map, at(r.a), at(r.b), kRay, 1, cv::LINE_AA);
  for (std::size_t i = 1; i < s.path.size(); ++i) {
    cv::line(map, at(s.path[i - 1]), at(s.path[i]), kPath, 2, cv::LINE_AA);
  }
  for (const Segment& l : s.lines) cv::line(map, at(l.a), at(l.b), kLine, 3, cv::LINE_AA);
  const int marble_px = std::max(3, pixels(marble_radius_));
  for (const Find& f : s.finds) {
    cv::circle(map, at(f.position), marble_px, kCollected, cv::FILLED, cv::LINE_AA);
  }
  for (const MarbleMark& m : s.lidar) {
    cv::circle(map, at(m.position), marble_px + 2, byConfidence(kLidar, m.confidence), 2,
               cv::LINE_AA);
  }
  for (const MarbleMark& m : s.camera) {
    cv::circle(map, at(m.position), marble_px + 5, byConfidence(kCamera, m.confidence), 2,
               cv::LINE_AA);
  }
  for (const MarbleMark& m : s.fused) {
    const cv::Scalar c = byConfidence(kFused, m.confidence);
    cv::circle(map, at(m.position), marble_px, c, 3, cv::LINE_AA);
    std::ostringstream conf;
    conf << std::fixed << std::setprecision(2) << m.confidence;
    text(map, conf.str(), at(m.position) + cv::Point(marble_px + 4, -marble_px), 0.4, c);
  }
  if (s.goal) {
    const cv::Point g = at(s.goal->position);
    cv::drawMarker(map, g, kGoal, cv::MARKER_TILTED_CROSS, 14, 2, cv::LINE_AA);
    if (s.goal->tolerance > 0) cv::circle(map, g, pixels(s.goal->tolerance), kGoal, 1, cv::LINE_AA);
  }
  if (s.pose) {
    const cv::Point c = at(s.pose->position());
    const int r = std::max(5, pixels(kRobotRadius));
    cv::circle(map, c, r, kRobot, cv::FILLED, cv::LINE_AA);
    const Vec2 nose = s.pose->position() +
                      2.0 * kRobotRadius * Vec2(std::cos(s.pose->theta), std::sin(s.pose->theta));
    cv::line(map, c, at(nose), cv::Scalar(0, 220, 255), 2, cv::LINE_AA);
  }
}

cv::Mat Painter::frame(const Scene& s) const {
  cv::Mat out = canvas();
  cv::Mat map = out(mapArea());
  drawLive(map, s);
  text(out, statusLine(s), {10, 21}, 0.6, cv::Scalar(255, 255, 255), 1);

  cv::Mat panel = out(cv::Rect(base_.cols, kBarHeight, kPanelWidth, out.rows - kBarHeight));
  int y = 20;
  text(panel, "camera", {10, y});
  y += 8;
  if (s.camera_frame) cameraInset(panel, *s.camera_frame, y);
  y += (kPanelWidth - 20) * 3 / 4 + 24;
  text(panel, "room plan" + (s.plan_policy.empty() ? "" : " (" + s.plan_policy + ")"), {10, y});
  y += 22;
  // The plan's rooms in order, searched ones ticked, the current one in red.
  int x = 10;
  const std::vector<int> searched = s.mission ? s.mission->rooms_searched : std::vector<int>{};
  if (s.plan.empty()) text(panel, "no ROOM_PLAN (the planner's own order)", {10, y}, 0.45);
  for (int room : s.plan) {
    const bool done = std::find(searched.begin(), searched.end(), room) != searched.end();
    const bool current = s.mission && s.mission->current_room == room;
    const std::string label = std::to_string(room) + (done ? "+" : "");
    text(panel, label, {x, y}, 0.5,
         current ? cv::Scalar(0, 0, 220)
         : done  ? cv::Scalar(0, 140, 0)
                 : kText,
         current ? 2 : 1);
    x += 14 * static_cast<int>(label.size()) + 10;
    if (x > kPanelWidth - 40) {
      x = 10;
      y += 20;
    }
  }
  y += 26;
  text(panel, "searched: " + joined(searched), {10, y}, 0.45);
  y += 20;
  if (s.mission) {
    std::ostringstream d;
    d << std::fixed << std::setprecision(1) << "distance " << s.mission->distance << " m";
    text(panel, d.str() + (s.path_planner.empty() ? "" : ", path: " + s.path_planner), {10, y},
         0.45);
  }
  y += 28;
  legend(panel, y);
  return out;
}

cv::Mat Painter::summary(const Scene& s) const {
  cv::Mat out = canvas();
  cv::Mat map = out(mapArea());
  const auto at = [&](const Vec2& p) { return view_.at(p); };
  drawTrail(map, s.trail, at, 2);
  const int marble_px = std::max(3, pixels(marble_radius_));
  for (std::size_t i = 0; i < s.finds.size(); ++i) {
    const cv::Point p = at(s.finds[i].position);
    cv::circle(map, p, marble_px, kCollected, cv::FILLED, cv::LINE_AA);
    text(map, std::to_string(i + 1), p + cv::Point(marble_px + 2, -marble_px), 0.5, kCollected, 2);
  }
  text(out, "summary: " + statusLine(s), {10, 21}, 0.6, cv::Scalar(255, 255, 255), 1);

  cv::Mat panel = out(cv::Rect(base_.cols, kBarHeight, kPanelWidth, out.rows - kBarHeight));
  int y = 22;
  text(panel, "marbles found (" + std::to_string(s.finds.size()) + ")", {10, y}, 0.55);
  y += 22;
  for (std::size_t i = 0; i < s.finds.size() && y < panel.rows - 120; ++i) {
    const Find& f = s.finds[i];
    text(panel,
         std::to_string(i + 1) + ". at " + seconds(f.utime) + ", room " + std::to_string(f.room),
         {16, y}, 0.45);
    y += 18;
  }
  y += 14;
  const std::vector<int> searched = s.mission ? s.mission->rooms_searched : std::vector<int>{};
  text(panel, "rooms searched, in order:", {10, y}, 0.55);
  y += 22;
  // Wrapped at the panel's width.
  std::string row;
  for (int room : searched) {
    const std::string next = row + (row.empty() ? "" : " ") + std::to_string(room);
    if (next.size() > 30) {
      text(panel, row, {16, y}, 0.45);
      y += 18;
      row = std::to_string(room);
    } else {
      row = next;
    }
  }
  text(panel, row.empty() ? "-" : row, {16, y}, 0.45);
  y += 26;
  if (s.mission) {
    std::ostringstream d;
    d << std::fixed << std::setprecision(1) << "distance " << s.mission->distance << " m, "
      << s.mission->state;
    text(panel, d.str(), {10, y}, 0.45);
    y += 20;
  }
  text(panel, "trail: green (start) to red (end)", {10, y}, 0.45);
  return out;
}

}  // namespace marblebot::viewer
