// The occupancy map's beam traversal on drawn beams, against geometry computed here another
// way: one beam at a time into a fresh 4 × 3 m map, from inside or outside it, with a
// return or without. The cells it touches are exactly those whose square the beam's segment
// crosses (to a micrometre, away from cell edges), each cleared once; a return marks
// the one cell hit_depth beyond it, if that cell is in the map, and nothing else.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

#include "common/rng.h"
#include "perception/occupancy_map.h"

namespace marblebot::perception {
namespace {

OccupancyConfig smallMap() {
  OccupancyConfig c;
  c.resolution = 0.1;
  c.origin = Vec2(-2.0, -1.5);
  c.width = 40;
  c.height = 30;
  return c;
}

// Distance from point p to the axis-aligned square [lo, lo + side]².
double distanceToSquare(const Vec2& p, const Vec2& lo, double side) {
  const double dx = std::max({lo.x() - p.x(), 0.0, p.x() - (lo.x() + side)});
  const double dy = std::max({lo.y() - p.y(), 0.0, p.y() - (lo.y() + side)});
  return std::hypot(dx, dy);
}

// Whether segment a-b meets the square [lo, lo + side]² (Liang–Barsky clipping).
bool segmentMeetsSquare(const Vec2& a, const Vec2& b, const Vec2& lo, double side) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    const double p = d[axis], q0 = lo[axis] - a[axis], q1 = lo[axis] + side - a[axis];
    if (p == 0.0) {
      if (q0 > 0.0 || q1 < 0.0) return false;
      continue;
    }
    double ta = q0 / p, tb = q1 / p;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta), t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

double pointToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double t =
      d.squaredNorm() > 0.0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

// Distance from segment a-b to the square: 0 when they meet, else the least of the ends'
// distances to the square and the corners' distances to the segment.
double segmentToSquare(const Vec2& a, const Vec2& b, const Vec2& lo, double side) {
  if (segmentMeetsSquare(a, b, lo, side)) return 0.0;
  double best = std::min(distanceToSquare(a, lo, side), distanceToSquare(b, lo, side));
  for (const Vec2& corner :
       {lo, Vec2(lo + Vec2(side, 0)), Vec2(lo + Vec2(0, side)), Vec2(lo + Vec2(side, side))})
    best = std::min(best, pointToSegment(corner, a, b));
  return best;
}

TEST(OccupancyMapProperties, ABeamTouchesTheCellsItsSegmentCrossesAndHitsOnlyItsEnd) {
  std::mt19937_64 rng(20261224);
  const OccupancyConfig config = smallMap();
  const double res = config.resolution;
  int hits_inside = 0, from_outside = 0;
  for (int k = 0; k < 300; ++k) {
    OccupancyMap map(config);
    const Vec2 sensor(uniform(rng, -2.6, 2.6), uniform(rng, -2.0, 2.0));
    const double angle = uniform(rng, -M_PI, M_PI);
    const bool has_return = uniform01(rng) < 0.7;
    const double range = uniform(rng, 0.05, 4.0);
    Scan scan;
    scan.angle_min = angle;
    scan.angle_increment = 0.01;
    scan.range_max = 3.0;
    scan.ranges = {has_return ? static_cast<float>(range) : std::numeric_limits<float>::infinity()};
    const double read = scan.ranges[0];
    const bool hit = has_return && read <= scan.range_max;
    const Pose2D robot{sensor.x(), sensor.y(), 0.0};
    map.integrate(scan, robot);
    const Vec2 dir(std::cos(angle), std::sin(angle));
    const Vec2 end = sensor + (hit ? read + config.hit_depth : scan.range_max) * dir;
    int end_col = -1, end_row = -1;
    const bool end_inside = hit && map.cellOf(end, &end_col, &end_row);
    hits_inside += end_inside;
    int c0, r0;
    from_outside += !map.cellOf(sensor, &c0, &r0);
    SCOPED_TRACE(::testing::Message() << "beam " << k << " from " << sensor.transpose() << " at "
                                      << angle << ", range " << read);
    for (int r = 0; r < map.height(); ++r) {
      for (int c = 0; c < map.width(); ++c) {
        const Vec2 lo = config.origin + Vec2(c * res, r * res);
        const double d = segmentToSquare(sensor, end, lo, res);
        if (end_inside && c == end_col && r == end_row) {
          ASSERT_TRUE(map.known(c, r));
          ASSERT_NEAR(map.logOdds(c, r), config.hit, 1e-6) << "the end cell is hit";
          continue;
        }
        if (d > 1e-6) {
          ASSERT_FALSE(map.known(c, r)) << "cell (" << c << ", " << r << ") is " << d << " m off";
        } else if (segmentMeetsSquare(sensor, end, lo + Vec2(1e-6, 1e-6), res - 2e-6)) {
          ASSERT_TRUE(map.known(c, r)) << "cell (" << c << ", " << r << ") is crossed";
          ASSERT_NEAR(map.logOdds(c, r), config.miss, 1e-6) << "cell (" << c << ", " << r << ")";
        }
      }
    }
  }
  EXPECT_GT(hits_inside, 50);
  EXPECT_GT(from_outside, 30);
}

// A return whose cell lies on the map's west or south edge (the end exactly at x or y = 0
// of the map's frame, in binary-exact numbers) is in the map: that border cell is hit.
TEST(OccupancyMapProperties, AReturnOnTheMapsWestOrSouthEdgeHitsTheBorderCell) {
  OccupancyConfig config;
  config.resolution = 0.125;
  config.origin = Vec2(0.0, 0.0);
  config.width = 32;
  config.height = 24;
  config.hit_depth = 0.25;
  struct Case {
    double angle;
    float range;
    int col, row;
  };
  // From (2, 1): west 1.75 + 0.25 to x = 0; south 0.75 + 0.25 to y = 0.
  for (const Case& c : {Case{M_PI, 1.75f, 0, 8}, Case{-M_PI / 2, 0.75f, 16, 0}}) {
    OccupancyMap map(config);
    Scan scan;
    scan.angle_min = c.angle;
    scan.angle_increment = 0.01;
    scan.range_max = 3.0;
    scan.ranges = {c.range};
    map.integrate(scan, Pose2D{2.0, 1.0, 0.0});
    EXPECT_NEAR(map.logOdds(c.col, c.row), config.hit, 1e-6) << "angle " << c.angle;
  }
}

}  // namespace
}  // namespace marblebot::perception
