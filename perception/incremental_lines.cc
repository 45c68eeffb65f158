#include "perception/incremental_lines.h"

#include <cmath>

namespace marblebot::perception {
namespace {

// Grows one line from `start`; returns the end (exclusive) of the points it took.
std::size_t growLine(std::span<const Vec2> points, std::size_t start, const LineConfig& config,
                     LineAccumulator* acc) {
  const std::size_t seed = static_cast<std::size_t>(std::max(2, config.seed_points));
  for (std::size_t i = start; i < start + seed; ++i) acc->add(points[i]);
  Line previous = acc->fit();
  const double tolerance = config.distanceTolerance();
  std::size_t end = start + seed;
  for (; end < points.size(); ++end) {
    const Vec2& p = points[end];
    if (std::abs(previous.distance(p)) > tolerance) break;
    const double allowed = config.theta_max + config.theta_sigmas * acc->alphaSigma();
    acc->add(p);
    const Line current = acc->fit();
    if (directionDiff(current.alpha, previous.alpha) > allowed) {
      acc->remove(p);  // put the last point back
      break;
    }
    previous = current;
  }
  return end;
}

}  // namespace

std::vector<Line> incrementalLines(std::span<const Vec2> points, const LineConfig& config) {
  std::vector<Line> lines;
  const std::size_t seed = static_cast<std::size_t>(std::max(2, config.seed_points));
  const double tolerance = config.distanceTolerance();
  std::size_t start = 0;
  while (start + seed <= points.size()) {
    LineAccumulator acc;
    // A starting window across a corner or a marble edge is no line: slide on by one.
    for (std::size_t i = start; i < start + seed; ++i) acc.add(points[i]);
    if (acc.fit().rms > 0.5 * tolerance) {
      ++start;
      continue;
    }
    LineAccumulator grow;
    const std::size_t end = growLine(points, start, config, &grow);
    const Line line = fitLine(points.subspan(start, end - start));
    if (acceptLine(line, config)) lines.push_back(line);
    start = end;
  }
  return lines;
}

std::vector<Line> incrementalLines(const std::vector<Segment>& segments, const LineConfig& config) {
  std::vector<Line> lines;
  for (const Segment& segment : segments) {
    const std::vector<Vec2> points = robotPoints(segment);
    for (const Line& line : incrementalLines(std::span<const Vec2>(points), config)) {
      lines.push_back(line);
    }
  }
  return lines;
}

}  // namespace marblebot::perception
