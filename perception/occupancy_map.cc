#include "perception/occupancy_map.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <utility>

#include "common/grid_traversal.h"

namespace marblebot::perception {

OccupancyMap::OccupancyMap(OccupancyConfig config)
    : config_(config),
      cells_(static_cast<std::size_t>(config.width) * config.height, 0.0f),
      seen_(cells_.size(), 0) {}

bool OccupancyMap::cellOf(const Vec2& world, int* col, int* row) const {
  const Vec2 rel = (world - config_.origin) / config_.resolution;
  *col = static_cast<int>(std::floor(rel.x()));
  *row = static_cast<int>(std::floor(rel.y()));
  return *col >= 0 && *row >= 0 && *col < config_.width && *row < config_.height;
}

Vec2 OccupancyMap::cellCentre(int col, int row) const {
  return config_.origin + config_.resolution * Vec2(col + 0.5, row + 0.5);
}

void OccupancyMap::update(std::size_t cell, double delta) {
  cells_[cell] =
      static_cast<float>(std::clamp(cells_[cell] + delta, -config_.clamp, config_.clamp));
  seen_[cell] = 1;
}

// Liang–Barsky: clips the segment a -> b (cell coordinates) to [0, width] x [0, height];
// false when it lies outside.
bool OccupancyMap::clipToMap(Vec2& a, Vec2& b) const {
  const Vec2 d = b - a;
  double t0 = 0.0, t1 = 1.0;
  // One (p, q) pair per side of the map: left, right, bottom, top.
  const std::array<std::pair<double, double>, 4> sides = {{{-d.x(), a.x()},
                                                           {d.x(), config_.width - a.x()},
                                                           {-d.y(), a.y()},
                                                           {d.y(), config_.height - a.y()}}};
  for (const auto& [p, q] : sides) {
    if (p == 0.0) {
      if (q < 0.0) return false;
      continue;
    }
    const double r = q / p;
    if (p < 0.0) {
      t0 = std::max(t0, r);
    } else {
      t1 = std::min(t1, r);
    }
  }
  if (t0 > t1) return false;
  const Vec2 start = a;
  a = start + t0 * d;
  b = start + t1 * d;
  return true;
}

// Walks the cells from `from` to `to` (Amanatides–Woo), clearing all but the last, which
// is marked occupied when the beam hit something there. The map is a rectangle, so a beam
// with both ends inside it stays inside: only beams that leave it check each cell.
// A beam from or to far outside the map (a garbage pose far away, issue 13's fuzzing:
// 1e155 m) is first clipped to the map's rectangle: the cells it can touch are inside, and
// the coordinates then fit in an int (converting 1e155 is undefined, and a walk that long
// would hang the node).
void OccupancyMap::traceBeam(const Vec2& from, const Vec2& to, bool hit) {
  Vec2 a = (from - config_.origin) / config_.resolution;
  Vec2 b = (to - config_.origin) / config_.resolution;
  if (!a.allFinite() || !b.allFinite()) return;
  const bool end_inside =
      b.x() >= 0.0 && b.y() >= 0.0 && b.x() < config_.width && b.y() < config_.height;
  if (!end_inside ||
      !(a.x() >= 0.0 && a.y() >= 0.0 && a.x() < config_.width && a.y() < config_.height)) {
    if (!clipToMap(a, b)) return;  // the beam misses the map
    if (!end_inside) hit = false;  // its end is outside: no cell is marked occupied
  }
  const int end_col = static_cast<int>(std::floor(b.x()));
  const int end_row = static_cast<int>(std::floor(b.y()));
  GridRay ray(a, b - a, 1.0);
  const bool contained = inside(ray.col(), ray.row()) && inside(end_col, end_row);
  // Each step moves one cell along one axis, so the walk reaches the end cell in exactly
  // `direct` steps, all inside the ends' bounding box. An end within ~1e-13 of a grid
  // vertex can round the walk past beside its end cell (3413 of 20 million beams drawn with
  // an end or a start on a vertex, in a check): the two spare steps stop it, and cells past
  // `direct` are bounds-checked, as they may lie outside the map when the end is in a
  // border cell.
  const int direct = std::abs(end_col - ray.col()) + std::abs(end_row - ray.row());
  for (int i = 0; i < direct + 2 && !(ray.col() == end_col && ray.row() == end_row); ++i) {
    if ((contained && i < direct) || inside(ray.col(), ray.row()))
      update(index(ray.col(), ray.row()), config_.miss);
    ray.step();
  }
  if (inside(end_col, end_row)) update(index(end_col, end_row), hit ? config_.hit : config_.miss);
}

void OccupancyMap::integrate(const Scan& scan, const Pose2D& robot, const std::vector<bool>& skip) {
  const Vec2 sensor = toParent(robot, scan.mount);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (!skip.empty() && skip[i]) continue;
    double range = scan.ranges[i];
    if (std::isnan(range)) continue;
    const bool hit = std::isfinite(range) && range <= scan.range_max;
    if (!hit) range = scan.range_max;
    if (range < scan.range_min) continue;
    const double angle = robot.theta + scan.angle_min + scan.angle_increment * double(i);
    const Vec2 dir(std::cos(angle), std::sin(angle));
    traceBeam(sensor, sensor + (hit ? range + config_.hit_depth : range) * dir, hit);
  }
}

int OccupancyMap::classify(int col, int row) const {
  if (!known(col, row)) return -1;
  const double p = 1.0 - 1.0 / (1.0 + std::exp(logOdds(col, row)));
  if (p > config_.occupied_thresh) return 1;
  if (p < config_.free_thresh) return 0;
  return -1;
}

std::vector<std::int8_t> OccupancyMap::toPercent() const {
  std::vector<std::int8_t> out(cells_.size(), -1);
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    if (!seen_[i]) continue;
    const double p = 1.0 - 1.0 / (1.0 + std::exp(cells_[i]));
    out[i] = static_cast<std::int8_t>(std::lround(100.0 * p));
  }
  return out;
}

void OccupancyMap::write(const std::string& stem) const {
  cv::Mat image(config_.height, config_.width, CV_8UC1);
  for (int row = 0; row < config_.height; ++row) {
    for (int col = 0; col < config_.width; ++col) {
      const int c = classify(col, row);
      image.at<std::uint8_t>(config_.height - 1 - row, col) = c == 1 ? 0 : c == 0 ? 254 : 205;
    }
  }
  const std::string png = stem + ".png";
  if (!cv::imwrite(png, image)) throw std::runtime_error("cannot write " + png);
  std::ofstream yaml(stem + ".yaml");
  yaml << "image: " << std::filesystem::path(png).filename().string() << "\n"
       << "resolution: " << config_.resolution << "\n"
       << "origin: [" << config_.origin.x() << ", " << config_.origin.y() << ", 0.0]\n"
       << "negate: 0\n"
       << "occupied_thresh: " << config_.occupied_thresh << "\n"
       << "free_thresh: " << config_.free_thresh << "\n";
  if (!yaml) throw std::runtime_error("cannot write " + stem + ".yaml");
}

}  // namespace marblebot::perception
