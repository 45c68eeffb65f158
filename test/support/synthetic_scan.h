// Hand-made lidar sweeps for unit tests (control and perception): the reference lidar's
// geometry (sim::LidarConfig's defaults: 200 beams over ±2.27 rad, mount 0.2 m ahead,
// 10 m range) cast against straight walls and circles by exact ray intersection, with
// optional Gaussian noise from the project's own deterministic generator (common/rng.h), so
// a test's noisy scan is the same on every standard library. Header-only.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "common/geometry.h"
#include "common/laser_scan.h"
#include "common/rng.h"
#include "sim/lidar.h"

namespace marblebot::testing {

struct Wall {
  Vec2 a, b;
};
// A marble's section at the lidar's height (0.49 m for a 0.5 m sphere at 0.4 m), or any
// round obstacle.
struct Disc {
  Vec2 centre;
  double radius = 0.49;
};

struct SyntheticWorld {
  std::vector<Wall> walls;
  std::vector<Disc> discs;
};

inline constexpr double kNoHit = std::numeric_limits<double>::infinity();

// Distance along the unit ray o + t d to the wall, or kNoHit.
inline double rayWall(const Vec2& o, const Vec2& d, const Wall& w) {
  const Vec2 e = w.b - w.a;
  const double den = d.x() * e.y() - d.y() * e.x();
  if (std::abs(den) < 1e-12) return kNoHit;
  const Vec2 ao = w.a - o;
  const double t = (ao.x() * e.y() - ao.y() * e.x()) / den;
  const double s = (ao.x() * d.y() - ao.y() * d.x()) / den;
  return t > 0 && s >= 0 && s <= 1 ? t : kNoHit;
}

// Distance along the unit ray o + t d to the circle's near side, or kNoHit.
inline double rayDisc(const Vec2& o, const Vec2& d, const Disc& c) {
  const Vec2 oc = o - c.centre;
  const double b = oc.dot(d), cc = oc.squaredNorm() - c.radius * c.radius;
  const double disc = b * b - cc;
  if (disc < 0) return kNoHit;
  const double t = -b - std::sqrt(disc);
  return t > 0 ? t : kNoHit;
}

// The sweep of the reference lidar for a robot at `robot` (world frame). A beam with no
// hit within range reads +infinity; with sigma > 0 a hit gets N(0, sigma) noise (seeded)
// and is clamped to [range_min, range_max], as the simulator does.
inline LaserScan makeScan(const SyntheticWorld& world, const Pose2D& robot = {}, double sigma = 0.0,
                          unsigned seed = 1, int beams = 200, std::int64_t utime = 1'000'000,
                          std::int64_t tick = 10) {
  sim::LidarConfig lidar;
  lidar.beams = beams;
  LaserScan scan;
  scan.utime = utime;
  scan.tick = tick;
  scan.angle_min = lidar.angle_min;
  scan.angle_increment = lidar.angleIncrement();
  scan.range_min = lidar.range_min;
  scan.range_max = lidar.range_max;
  scan.mount = Vec2(lidar.mount_x, 0.0);
  std::mt19937_64 rng(seed);
  const Vec2 origin = toParent(robot, scan.mount);
  for (int i = 0; i < beams; ++i) {
    const double a = robot.theta + scan.angle_min + scan.angle_increment * i;
    const Vec2 d(std::cos(a), std::sin(a));
    double t = kNoHit;
    for (const Wall& w : world.walls) t = std::min(t, rayWall(origin, d, w));
    for (const Disc& c : world.discs) t = std::min(t, rayDisc(origin, d, c));
    if (t > scan.range_max) {
      scan.ranges.push_back(std::numeric_limits<float>::infinity());
      continue;
    }
    if (sigma > 0) t += sigma * standardNormal(rng);
    scan.ranges.push_back(static_cast<float>(std::clamp(t, scan.range_min, scan.range_max)));
  }
  return scan;
}

}  // namespace marblebot::testing
