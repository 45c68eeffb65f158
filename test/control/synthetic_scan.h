// Scans built from a few shapes in the robot frame, with the simulated lidar's geometry
// (sim/lidar_config.h: 200 beams over about 260°, mount 0.2 m ahead): the inputs for driving
// the real engine with known situations.
#pragma once

#include <cmath>
#include <limits>
#include <vector>

#include "control/scan.h"
#include "sim/lidar_config.h"

namespace marblebot::control::testing {

struct Segment {
  Vec2 a, b;
};
struct Circle {
  Vec2 centre;
  double radius;
};

inline double raySegment(const Vec2& o, const Vec2& d, const Segment& s) {
  const Vec2 e = s.b - s.a;
  const double den = d.x() * e.y() - d.y() * e.x();
  if (std::abs(den) < 1e-12) return std::numeric_limits<double>::infinity();
  const Vec2 w = s.a - o;
  const double t = (w.x() * e.y() - w.y() * e.x()) / den;
  const double u = (w.x() * d.y() - w.y() * d.x()) / den;
  if (t < 0.0 || u < 0.0 || u > 1.0) return std::numeric_limits<double>::infinity();
  return t;
}

inline double rayCircle(const Vec2& o, const Vec2& d, const Circle& c) {
  const Vec2 m = o - c.centre;
  const double b = m.dot(d);
  const double disc = b * b - (m.squaredNorm() - c.radius * c.radius);
  if (disc < 0.0) return std::numeric_limits<double>::infinity();
  const double t = -b - std::sqrt(disc);
  return t >= 0.0 ? t : std::numeric_limits<double>::infinity();
}

struct ScanBuilder {
  std::vector<Segment> segments;
  std::vector<Circle> circles;

  Scan build(std::int64_t utime = 1'000'000, std::int64_t tick = 10) const {
    Scan s;
    s.utime = utime;
    s.tick = tick;
    const sim::LidarConfig lidar;  // the simulated lidar's geometry, from its one place
    s.angle_min = lidar.angle_min;
    const int beams = lidar.beams;
    s.angle_increment = lidar.angleIncrement();
    s.range_min = lidar.range_min;
    s.range_max = lidar.range_max;
    s.mount = Vec2(lidar.mount_x, 0.0);
    for (int i = 0; i < beams; ++i) {
      const double a = s.angle_min + i * s.angle_increment;
      const Vec2 d(std::cos(a), std::sin(a));
      double r = std::numeric_limits<double>::infinity();
      for (const auto& seg : segments) r = std::min(r, raySegment(s.mount, d, seg));
      for (const auto& c : circles) r = std::min(r, rayCircle(s.mount, d, c));
      s.ranges.push_back(r <= s.range_max ? static_cast<float>(r)
                                          : std::numeric_limits<float>::infinity());
    }
    return s;
  }
};

inline std::string engineFile(const char* name) {
  return std::string(MARBLEBOT_SOURCE_DIR) + "/control/" + name;
}

}  // namespace marblebot::control::testing
