#include "tools/eval/perception_scoring.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "common/rng.h"

namespace marblebot::perception::eval {

int Matching::matched() const {
  return static_cast<int>(std::count_if(truth_to_detection.begin(), truth_to_detection.end(),
                                        [](int d) { return d >= 0; }));
}

Matching matchOneToOne(const std::vector<Vec2>& truths, const std::vector<Vec2>& detections,
                       const std::vector<double>& gates) {
  Matching m;
  m.truth_to_detection.assign(truths.size(), -1);
  m.detection_to_truth.assign(detections.size(), -1);
  std::vector<std::tuple<double, int, int>> pairs;  // distance, truth, detection
  for (std::size_t t = 0; t < truths.size(); ++t) {
    for (std::size_t d = 0; d < detections.size(); ++d) {
      const double dist = (truths[t] - detections[d]).norm();
      if (dist < gates[t]) pairs.emplace_back(dist, static_cast<int>(t), static_cast<int>(d));
    }
  }
  std::sort(pairs.begin(), pairs.end());
  for (const auto& [dist, t, d] : pairs) {
    if (m.truth_to_detection[t] >= 0 || m.detection_to_truth[d] >= 0) continue;
    m.truth_to_detection[t] = d;
    m.detection_to_truth[d] = t;
  }
  return m;
}

Visibility lidarVisibility(int beams, double range) {
  if (beams <= 0 || range > kLidarMaxRange) return Visibility::kUnseen;
  return beams >= kLidarVisibleBeams ? Visibility::kVisible : Visibility::kGlimpse;
}

Visibility cameraVisibility(int pixels, double distance) {
  if (pixels <= 0 || distance > kCameraMaxDistance) return Visibility::kUnseen;
  return pixels >= kCameraVisiblePixels ? Visibility::kVisible : Visibility::kGlimpse;
}

double cameraGate(double marble_radius, double distance) {
  return marble_radius + kCameraClaimedRangeError * distance;
}

double nearestCornerDistance(const Vec2& p, const std::vector<Vec2>& corners) {
  double best = std::numeric_limits<double>::infinity();
  for (const Vec2& c : corners) best = std::min(best, (c - p).norm());
  return best;
}

bool wallVisible(const WallView& wall) { return wall.beams >= 6 && wall.span >= 0.5; }
bool wallLong(const WallView& wall) { return wallVisible(wall) && wall.span >= 1.0; }

WallView wallView(const Line& wall_robot, const std::vector<Vec2>& hits) {
  WallView v;
  v.line = wall_robot;
  v.beams = static_cast<int>(hits.size());
  // The hits lie on one line: the extent is the largest distance between two of them.
  const Vec2 along(-std::sin(wall_robot.alpha), std::cos(wall_robot.alpha));
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Vec2& h : hits) {
    lo = std::min(lo, along.dot(h));
    hi = std::max(hi, along.dot(h));
  }
  v.span = hits.empty() ? 0.0 : hi - lo;
  return v;
}

LineCounts& LineCounts::operator+=(const LineCounts& o) {
  visible += o.visible;
  found += o.found;
  long_visible += o.long_visible;
  long_found += o.long_found;
  detections += o.detections;
  false_lines += o.false_lines;
  return *this;
}

LineCounts scoreLines(const std::vector<Line>& lines, const std::vector<WallView>& walls) {
  LineCounts c;
  std::vector<bool> matched(walls.size(), false);
  for (const Line& line : lines) {
    bool any = false;
    for (std::size_t w = 0; w < walls.size(); ++w) {
      if (matchesWall(line, walls[w].line, kLineMaxDr, kLineMaxDalpha)) {
        any = true;
        matched[w] = true;
      }
    }
    ++c.detections;
    c.false_lines += !any;
  }
  for (std::size_t w = 0; w < walls.size(); ++w) {
    if (!wallVisible(walls[w])) continue;
    ++c.visible;
    c.found += matched[w];
    if (!wallLong(walls[w])) continue;
    ++c.long_visible;
    c.long_found += matched[w];
  }
  return c;
}

Line idealWallFit(const std::vector<Vec2>& hits, const Vec2& mount, double sigma,
                  std::mt19937_64& rng) {
  std::vector<Vec2> noisy;
  noisy.reserve(hits.size());
  for (const Vec2& h : hits) {
    const Vec2 beam = (h - mount).normalized();
    noisy.push_back(h + sigma * standardNormal(rng) * beam);
  }
  return fitLine(noisy);
}

double ratio(long num, long den) {
  return den > 0 ? static_cast<double>(num) / static_cast<double>(den)
                 : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace marblebot::perception::eval
