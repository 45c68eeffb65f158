#include "sim/lidar.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "sim/ray_casting.h"
#include "test/sim/sensor_worlds.h"

namespace marblebot::sim {
namespace {

using testing::Box;
using testing::makeGrid;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;

// The box world: 5 m × 4 m at 5 cm cells, a one-cell wall all round and a solid block.
// Free space is `kInner` minus `kBlock`; both are cell-aligned, so the analytic ranges
// below are exact.
const Box kInner{-2.45, -1.95, 2.45, 1.95};
const Box kBlock{0.5, 0.5, 1.0, 1.2};

GridMap boxWorld() {
  return makeGrid(100, 80, 0.05, Vec2(-2.5, -2.0), [](double x, double y) {
    return !kInner.contains(x, y) || kBlock.contains(x, y);
  });
}

// Ray leaving the inside of `box`: distance to its boundary.
double exitDistance(const Box& box, const Vec2& o, const Vec2& d) {
  double t = kInf;
  if (d.x() > 0) t = std::min(t, (box.x1 - o.x()) / d.x());
  if (d.x() < 0) t = std::min(t, (box.x0 - o.x()) / d.x());
  if (d.y() > 0) t = std::min(t, (box.y1 - o.y()) / d.y());
  if (d.y() < 0) t = std::min(t, (box.y0 - o.y()) / d.y());
  return t;
}

// Ray from outside `box`: distance to where it enters (slab method), +inf if it misses.
double entryDistance(const Box& box, const Vec2& o, const Vec2& d) {
  double near = 0.0, far = kInf;
  const double lo[2] = {box.x0, box.y0}, hi[2] = {box.x1, box.y1};
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (o[k] < lo[k] || o[k] > hi[k]) return kInf;
      continue;
    }
    double t0 = (lo[k] - o[k]) / d[k], t1 = (hi[k] - o[k]) / d[k];
    if (t0 > t1) std::swap(t0, t1);
    near = std::max(near, t0);
    far = std::min(far, t1);
  }
  return near <= far ? near : kInf;
}

double analyticBoxRange(const Vec2& o, const Vec2& d, const Box& inner = kInner,
                        const Box& block = kBlock) {
  return std::min(exitDistance(inner, o, d), entryDistance(block, o, d));
}

bool inFreeSpace(const Vec2& p, double margin, const Box& in = kInner, const Box& bl = kBlock) {
  const Box inner{in.x0 + margin, in.y0 + margin, in.x1 - margin, in.y1 - margin};
  const Box block{bl.x0 - margin, bl.y0 - margin, bl.x1 + margin, bl.y1 + margin};
  return inner.contains(p.x(), p.y()) && !block.contains(p.x(), p.y());
}

LidarConfig exactLidar() {
  LidarConfig config;
  config.noise_sigma = 0.0;
  return config;
}

TEST(LidarTest, BoxWorldRangesMatchAnalyticForManyPoses) {
  const GridMap grid = boxWorld();
  const Scene scene{&grid, 2.0, {}};
  const LidarConfig config = exactLidar();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(-2.4, 2.4), uy(-1.9, 1.9), ut(-kPi, kPi);
  int poses = 0, beams_checked = 0;
  std::vector<float> ranges;
  while (poses < 300) {
    const Pose2D robot{ux(rng), uy(rng), ut(rng)};
    const Pose2D sensor = compose(robot, Pose2D{config.mount_x, 0.0, 0.0});
    if (!inFreeSpace(sensor.position(), 0.1)) continue;
    ++poses;
    castScan(scene, robot, config, nullptr, &ranges);
    ASSERT_EQ(ranges.size(), 200u);
    for (int i = 0; i < config.beams; ++i) {
      const double angle = sensor.theta + config.angle_min + i * config.angleIncrement();
      const double expected =
          analyticBoxRange(sensor.position(), Vec2(std::cos(angle), std::sin(angle)));
      ASSERT_NEAR(ranges[i], expected, 1e-3)
          << "pose " << robot.x << "," << robot.y << "," << robot.theta << " beam " << i;
      ++beams_checked;
    }
  }
  EXPECT_EQ(beams_checked, 300 * 200);
}

TEST(LidarTest, CoarseCellsAndAnOddOriginMatchAnalytic) {
  // 0.1008 m cells, the grid's corner at an arbitrary point; walls one cell thick round
  // the image and a block of cells (35..41) × (25..33), counted from the south-west.
  const double res = 0.1008;
  const Vec2 o(-3.3771, -2.0413);
  const int w = 60, h = 45;
  const Box inner{o.x() + res, o.y() + res, o.x() + (w - 1) * res, o.y() + (h - 1) * res};
  const Box block{o.x() + 35 * res, o.y() + 25 * res, o.x() + 42 * res, o.y() + 34 * res};
  const GridMap grid = makeGrid(w, h, res, o, [&](double x, double y) {
    return !inner.contains(x, y) || block.contains(x, y);
  });
  const Scene scene{&grid, 2.0, {}};
  const LidarConfig config = exactLidar();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ux(inner.x0, inner.x1), uy(inner.y0, inner.y1),
      ut(-kPi, kPi);
  std::vector<float> ranges;
  for (int poses = 0; poses < 200;) {
    const Pose2D robot{ux(rng), uy(rng), ut(rng)};
    const Pose2D sensor = compose(robot, Pose2D{config.mount_x, 0.0, 0.0});
    if (!inFreeSpace(sensor.position(), 0.05, inner, block)) continue;
    ++poses;
    castScan(scene, robot, config, nullptr, &ranges);
    for (int i = 0; i < config.beams; ++i) {
      const double angle = sensor.theta + config.angle_min + i * config.angleIncrement();
      const Vec2 d(std::cos(angle), std::sin(angle));
      const double expected =
          std::max(analyticBoxRange(sensor.position(), d, inner, block), config.range_min);
      ASSERT_NEAR(ranges[i], expected, 1e-3)
          << "pose " << robot.x << "," << robot.y << "," << robot.theta << " beam " << i;
    }
  }
}

TEST(LidarTest, GrazingRaysMatchAnalytic) {
  const GridMap grid = boxWorld();
  const Scene scene{&grid, 2.0, {}};
  // Rays nearly parallel to the walls and to the block's faces, and through its corners.
  const std::vector<Vec2> origins = {{-2.0, 1.9},  {-2.4, 1.2 + 1e-4}, {0.0, 0.0},
                                     {0.75, -1.9}, {1.0 + 1e-4, -1.0}, {-1.0, 0.5 - 1e-4}};
  const std::vector<double> angles = {0.0,
                                      1e-6,
                                      -1e-6,
                                      1e-3,
                                      -1e-3,
                                      kPi / 2,
                                      kPi / 2 + 1e-6,
                                      kPi / 2 - 1e-3,
                                      kPi,
                                      kPi - 1e-5,
                                      -kPi / 2 + 1e-4,
                                      0.01,
                                      -0.01,
                                      std::atan2(1.2, 1.0),
                                      std::atan2(0.5, 0.5)};
  for (const Vec2& o : origins) {
    for (const double a : angles) {
      const Vec2 d(std::cos(a), std::sin(a));
      const double expected = analyticBoxRange(o, d);
      EXPECT_NEAR(castRay(scene, o, d, 0.4, 20.0), expected, 1e-6)
          << "origin " << o.transpose() << " angle " << a;
    }
  }
}

// A marble whose near side is within range is seen though its centre is beyond it; one
// whose near side is beyond range is not (no walls: the marble alone). The beam at 0.4 m
// cuts a 0.5 m marble in a circle of radius √(0.5² − 0.1²).
TEST(LidarTest, AMarbleIsSeenUpToMaxRangeByItsNearSide) {
  const double section = std::sqrt(0.25 - 0.01);
  for (const double centre : {7.5, 8.3, 8.45, 8.6, 9.5}) {
    const Scene scene{nullptr, 2.0, {{1, Vec2(centre, 0.0), 0.5}}};
    const double range = castRay(scene, Vec2::Zero(), Vec2(1.0, 0.0), 0.4, 8.0);
    if (centre - section <= 8.0) {
      EXPECT_NEAR(range, centre - section, 1e-9) << "centre " << centre;
    } else {
      EXPECT_EQ(range, std::numeric_limits<double>::infinity()) << "centre " << centre;
    }
  }
}

// A wall drawn in the image as a diagonal line of cells touches itself only at cell
// corners. A beam through such a corner passes between two wall cells with no free face
// between them: the traversal steps one axis at a time (the row first on a tie), so it
// enters a wall cell there and must never slip through to the free cell beyond.
TEST(LidarTest, ABeamThroughTheCornerOfTwoDiagonalWallCellsStopsThere) {
  // 1 m cells (every coordinate below exact in binary); walls where col == row.
  const GridMap grid = makeGrid(20, 20, 1.0, Vec2(0, 0),
                                [](double x, double y) { return std::floor(x) == std::floor(y); });
  const Scene scene{&grid, 2.0, {}};
  const double to_corner = std::sqrt(0.5);
  for (int c = 2; c < 17; ++c) {
    // From the free cell south-east of the corner (c + 1, c + 1), north-west through it,
    // and back from the free cell north-west of it; then just off the corner each way.
    const Vec2 south_east(c + 1.5, c + 0.5), north_west(c + 0.5, c + 1.5);
    for (const double off : {0.0, 1e-7, -1e-7}) {
      // off 0: both components equal in magnitude, so the two grid lines tie exactly.
      const Vec2 nw = off == 0.0 ? Vec2(-1, 1).normalized()
                                 : Vec2(std::cos(3 * kPi / 4 + off), std::sin(3 * kPi / 4 + off));
      EXPECT_NEAR(castRay(scene, south_east, nw, 0.4, 30.0), to_corner, 1e-6)
          << "corner " << c + 1 << " from the south-east, off " << off;
      EXPECT_NEAR(castRay(scene, north_west, -nw, 0.4, 30.0), to_corner, 1e-6)
          << "corner " << c + 1 << " from the north-west, off " << off;
    }
  }
}

// Checks each beam of `ranges` (a sweep of the box world with one marble, cast from
// `robot`) against the analytic nearest of the box's walls and the marble's section circle.
// Returns how many beams met the circle.
int expectBoxAndMarbleRanges(const std::vector<float>& ranges, const Pose2D& robot,
                             const LidarConfig& config, const Vec2& marble, double section) {
  const Vec2 sensor =
      Vec2(robot.x, robot.y) + config.mount_x * Vec2(std::cos(robot.theta), std::sin(robot.theta));
  int marble_beams = 0;
  for (int i = 0; i < config.beams; ++i) {
    const double angle = robot.theta + config.angle_min + i * config.angleIncrement();
    const Vec2 d(std::cos(angle), std::sin(angle));
    const Vec2 oc = marble - sensor;
    const double b = oc.dot(d), c = oc.squaredNorm() - section * section;
    double expected = analyticBoxRange(sensor, d);
    if (b > 0 && b * b - c >= 0) {
      expected = std::min(expected, b - std::sqrt(b * b - c));
      ++marble_beams;
    }
    EXPECT_NEAR(ranges[static_cast<std::size_t>(i)], expected, 1e-3) << "beam " << i;
  }
  return marble_beams;
}

TEST(LidarTest, MarbleInFrontReadsItsSectionCircle) {
  const GridMap grid = boxWorld();
  const double radius = 0.5;
  const Scene scene{&grid, 2.0, {{3, Vec2(0.2, -0.5), radius}}};
  const LidarConfig config = exactLidar();
  const Pose2D robot{-1.0, -0.5, 0.0};
  const Vec2 sensor(-0.8, -0.5);
  const double section = std::sqrt(radius * radius - std::pow(config.mount_height - radius, 2));
  EXPECT_NEAR(sphereSectionRadius(radius, config.mount_height), section, 1e-12);
  // Straight ahead: the circle's near point.
  EXPECT_NEAR(castRay(scene, sensor, Vec2(1, 0), config.mount_height, 10.0), 1.0 - section, 1e-9);

  std::vector<float> ranges;
  castScan(scene, robot, config, nullptr, &ranges);
  const int marble_beams =
      expectBoxAndMarbleRanges(ranges, robot, config, Vec2(0.2, -0.5), section);
  // The section subtends 2·asin(0.49/1.0) ≈ 58°: about 44 beams of 1.3°.
  EXPECT_GE(marble_beams, 40);
  EXPECT_LE(marble_beams, 48);
}

// A sweep of another lidar, wholly to one side of the robot's heading (its first beam at
// +0.4 or -1.9 rad): its beams over the marble still read its section circle, by the same
// analytic ray test.
TEST(LidarTest, ASweepWhollyToOneSideSeesTheMarbleInIt) {
  const GridMap grid = boxWorld();
  const double radius = 0.5;
  const Vec2 marble(0.2, -0.5);
  const Scene scene{&grid, 2.0, {{3, marble, radius}}};
  for (const double side : {1.0, -1.0}) {
    LidarConfig config = exactLidar();
    config.angle_min = side > 0 ? 0.4 : -1.9;
    config.angle_max = side > 0 ? 1.9 : -0.4;
    config.beams = 60;
    const Pose2D robot{-1.0, -0.5, -side * 1.0};  // the marble 1 rad to that side
    std::vector<float> ranges;
    castScan(scene, robot, config, nullptr, &ranges);
    SCOPED_TRACE(::testing::Message() << "side " << side);
    const double section = sphereSectionRadius(radius, config.mount_height);
    EXPECT_GE(expectBoxAndMarbleRanges(ranges, robot, config, marble, section), 10);
  }
}

TEST(LidarTest, BeamAboveTheMarbleSeesTheWallBehind) {
  const GridMap grid = boxWorld();
  const Scene scene{&grid, 2.0, {{0, Vec2(0.2, -0.5), 0.5}}};
  const Vec2 sensor(-0.8, -0.5);
  EXPECT_NEAR(castRay(scene, sensor, Vec2(1, 0), 1.0, 10.0), 2.45 + 0.8, 1e-9);
  EXPECT_NEAR(castRay(scene, sensor, Vec2(1, 0), 0.999, 10.0),
              1.0 - std::sqrt(0.25 - 0.499 * 0.499), 1e-9);
}

TEST(LidarTest, NothingWithinRangeReadsInfinity) {
  // A 30 m free square: from its centre every wall is 14–15 m away, beyond range_max.
  const GridMap grid = makeGrid(300, 300, 0.1, Vec2(-15, -15), [](double x, double y) {
    return std::abs(x) > 14.0 || std::abs(y) > 14.0;
  });
  const LidarConfig config = exactLidar();
  const Pose2D robot{-0.2, 0.0, 0.0};  // sensor at the origin
  std::vector<float> ranges;

  Scene far_marble{&grid, 2.0, {{1, Vec2(10.6, 0.0), 0.5}}};  // section's near side 10.11 m
  castScan(far_marble, robot, config, nullptr, &ranges);
  for (float r : ranges) EXPECT_TRUE(std::isinf(r) && r > 0) << r;

  Scene near_marble{&grid, 2.0, {{1, Vec2(9.0, 0.0), 0.5}}};
  castScan(near_marble, robot, config, nullptr, &ranges);
  int finite = 0;
  for (float r : ranges) {
    if (std::isfinite(r)) {
      ++finite;
      EXPECT_LE(r, config.range_max);
      EXPECT_GE(r, 9.0 - 0.49);
    }
  }
  EXPECT_GT(finite, 0);
  EXPECT_TRUE(std::isinf(castRay(far_marble, Vec2::Zero(), Vec2(1, 0), 0.4, 10.0)));
}

TEST(LidarTest, HitNearerThanRangeMinReadsRangeMin) {
  const GridMap grid = boxWorld();
  const Scene scene{&grid, 2.0, {}};
  const LidarConfig config = exactLidar();
  // Sensor 3 cm short of the east wall, facing it.
  const Pose2D robot{2.45 - 0.03 - config.mount_x, 0.0, 0.0};
  std::vector<float> ranges;
  castScan(scene, robot, config, nullptr, &ranges);
  EXPECT_FLOAT_EQ(ranges[100], static_cast<float>(config.range_min));
}

TEST(LidarTest, NoiseHasTheConfiguredSigmaAndIsReproducible) {
  const GridMap grid = boxWorld();
  const Scene scene{&grid, 2.0, {}};
  LidarConfig config;
  config.noise_sigma = 0.01;
  const Pose2D robot{-1.0, -1.0, 0.3};
  std::vector<float> exact, noisy, again;
  castScan(scene, robot, exactLidar(), nullptr, &exact);
  std::mt19937_64 rng(42);
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int scan = 0; scan < 200; ++scan) {
    castScan(scene, robot, config, &rng, &noisy);
    for (int i = 0; i < config.beams; ++i) {
      const double e = noisy[i] - exact[i];
      sum += e, sum2 += e * e, ++n;
    }
  }
  const double mean = sum / n;
  const double sigma = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 3e-4);
  EXPECT_NEAR(sigma, 0.01, 3e-4);  // standard error of sigma here is about 4e-5

  std::mt19937_64 a(5), b(5);
  castScan(scene, robot, config, &a, &noisy);
  castScan(scene, robot, config, &b, &again);
  EXPECT_EQ(noisy, again);
  // No RNG or sigma 0: exact.
  castScan(scene, robot, config, nullptr, &again);
  EXPECT_EQ(again, exact);
}

TEST(LidarTest, NonFinitePoseSeesNothing) {
  const GridMap grid = boxWorld();
  const Scene scene{&grid, 2.0, {{0, Vec2(0.2, -0.5), 0.5}}};
  std::vector<float> ranges;
  std::mt19937_64 rng(1);
  for (const Pose2D& bad : {Pose2D{std::nan(""), 0, 0}, Pose2D{0, kInf, 0}, Pose2D{0, 0, -kInf}}) {
    castScan(scene, bad, LidarConfig{}, &rng, &ranges);
    ASSERT_EQ(ranges.size(), 200u);
    for (float r : ranges) EXPECT_TRUE(std::isinf(r));
  }
}

TEST(LidarTest, OutsideTheImageIsWall) {
  // A free grid with no wall cells at all: the image border stops every beam.
  const GridMap grid = makeGrid(40, 20, 0.1, Vec2(0, 0), [](double, double) { return false; });
  const Scene scene{&grid, 2.0, {}};
  EXPECT_NEAR(castRay(scene, Vec2(1.0, 1.0), Vec2(1, 0), 0.4, 10.0), 3.0, 1e-9);
  EXPECT_NEAR(castRay(scene, Vec2(1.0, 1.0), Vec2(0, -1), 0.4, 10.0), 1.0, 1e-9);
  EXPECT_EQ(castRay(scene, Vec2(-1.0, 1.0), Vec2(1, 0), 0.4, 10.0), 0.0);
}

}  // namespace
}  // namespace marblebot::sim
