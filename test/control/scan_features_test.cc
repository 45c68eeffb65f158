#include "control/scan_features.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <tuple>

#include "test/control/engine_file.h"
#include "test/support/synthetic_scan.h"

namespace marblebot::control {
namespace {

using marblebot::testing::makeScan;
using marblebot::testing::SyntheticWorld;

TEST(ScanFeatures, NoReturnsMeanFreeSpaceEverywhere) {
  const ScanFeatureConfig config;
  const ScanFeatures f = extractScanFeatures(makeScan({}), config);
  EXPECT_EQ(f.beams_used, 0);
  EXPECT_EQ(f.obstacle_distance, config.max_range);
  EXPECT_EQ(f.front, config.max_range);
  EXPECT_EQ(f.left_space, config.max_range);
  EXPECT_EQ(f.right_space, config.max_range);
}

TEST(ScanFeatures, NearestObstacleIsMeasuredFromTheRobotCentre) {
  SyntheticWorld world;
  world.discs.push_back({{1.0, 1.0}, 0.2});
  const ScanFeatures f = extractScanFeatures(makeScan(world), {});
  EXPECT_NEAR(f.obstacle_distance, std::sqrt(2.0) - 0.2, 0.02);
  EXPECT_NEAR(f.obstacle_bearing, M_PI / 4, 0.05);
  EXPECT_EQ(f.front, ScanFeatureConfig{}.max_range) << "outside the corridor ahead";
  EXPECT_LT(f.left_space, f.right_space);
}

TEST(ScanFeatures, FrontIsTheCorridorOfTheRobotsWidth) {
  SyntheticWorld world;
  world.walls.push_back({{2.0, -0.1}, {2.0, 0.1}});  // narrow post dead ahead
  world.walls.push_back({{1.0, 0.5}, {1.0, 0.9}});   // nearer, but beside the path
  const ScanFeatures f = extractScanFeatures(makeScan(world), {});
  EXPECT_NEAR(f.front, 2.0, 0.01);
  EXPECT_NEAR(f.obstacle_distance, std::hypot(1.0, 0.5), 0.05);
}

TEST(ScanFeatures, ExcludedCircleBeamsAreNotObstacles) {
  SyntheticWorld world;
  world.discs.push_back({{1.5, 0.0}, 0.5});
  world.walls.push_back({{-2.0, -1.0}, {3.0, -1.0}});  // a wall on the right
  const Scan scan = makeScan(world);
  const ScanFeatures with = extractScanFeatures(scan, {});
  const ScanFeatures without = extractScanFeatures(scan, {}, ExcludedCircle{{1.5, 0.0}, 0.65});
  EXPECT_NEAR(with.front, 1.0, 0.01);
  EXPECT_EQ(without.front, ScanFeatureConfig{}.max_range);
  EXPECT_GT(without.beams_excluded, 10);
  EXPECT_NEAR(without.obstacle_distance, 1.0, 0.02) << "the wall is still seen";
  EXPECT_LT(without.obstacle_bearing, -1.2);
}

// The side sectors are the beams whose angle lies in [side_min, side_max] (left) and its
// mirror [-side_max, -side_min] (right), bounds included; each is the mean free range over
// its beams. With the bounds set exactly on beam angles, a wall on one side only, and the
// expected mean summed here beam by beam, an off-by-one beam or the wrong side shows.
TEST(ScanFeatures, SideSectorsAreTheirBeamsBoundsIncluded) {
  for (const double side : {1.0, -1.0}) {
    SyntheticWorld world;
    world.walls.push_back({{-8.0, side * 1.2}, {8.0, side * 1.2}});  // a wall on one side
    const Scan scan = makeScan(world);
    const auto angle = [&](int i) {
      return scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    };
    // Beams lo..hi: 0.35 .. 1.55 rad on the left, their mirror images on the right.
    const int lo = side > 0 ? 115 : 199 - 160, hi = side > 0 ? 160 : 199 - 115;
    ScanFeatureConfig config;
    config.side_min_angle = side > 0 ? angle(lo) : -angle(hi);
    config.side_max_angle = side > 0 ? angle(hi) : -angle(lo);
    const auto free = [&](int i) {
      if (!std::isfinite(scan.ranges[i])) return config.max_range;
      const Vec2 p = scan.mount + scan.ranges[i] * Vec2(std::cos(angle(i)), std::sin(angle(i)));
      return std::min(p.norm(), config.max_range);
    };
    double mean = 0.0;
    for (int i = lo; i <= hi; ++i) mean += free(i);
    mean /= hi - lo + 1;
    ASSERT_NE(free(lo), free(hi)) << "the bound beams differ, so each one counts";
    const ScanFeatures f = extractScanFeatures(scan, config);
    EXPECT_NEAR(side > 0 ? f.left_space : f.right_space, mean, 1e-6) << "side " << side;
    EXPECT_LT(side > 0 ? f.left_space : f.right_space, 2.5) << "side " << side;
    EXPECT_EQ(side > 0 ? f.right_space : f.left_space, config.max_range)
        << "nothing on the other side";
  }
}

TEST(ScanFeatures, NanBeamsAreIgnoredAndShortBeamsAreHits) {
  Scan scan = makeScan({});
  scan.ranges[100] = std::numeric_limits<float>::quiet_NaN();
  scan.ranges[99] = 0.01f;  // below range_min: still a hit, at range_min
  const ScanFeatures f = extractScanFeatures(scan, {});
  EXPECT_EQ(f.beams_used, 1);
  EXPECT_NEAR(f.obstacle_distance, 0.2 + 0.08, 0.01);
}

TEST(ScanFeatures, ScanProblemsAreNamed) {
  Scan scan = makeScan({});
  EXPECT_EQ(scanProblem(scan), nullptr);
  scan.angle_increment = 0.0;
  EXPECT_NE(scanProblem(scan), nullptr);
  scan = makeScan({});
  scan.ranges.clear();
  EXPECT_NE(scanProblem(scan), nullptr);
  // Each field's defect, named; the rest of the scan good.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const auto problem = [&](auto&& spoil) {
    Scan s = makeScan({});
    spoil(s);
    const char* why = scanProblem(s);
    return std::string(why ? why : "none");
  };
  EXPECT_EQ(problem([&](Scan& s) { s.angle_min = nan; }), "angle_min is not finite");
  EXPECT_EQ(problem([&](Scan& s) { s.angle_increment = -0.01; }),
            "angle_increment must be positive");
  EXPECT_EQ(problem([&](Scan& s) { s.angle_increment = inf; }), "angle_increment must be positive");
  EXPECT_EQ(problem([&](Scan& s) { s.mount.y() = nan; }), "mount is not finite");
  for (const double bad : {0.0, -1.0, inf, nan}) {
    EXPECT_EQ(problem([&](Scan& s) { s.range_max = bad; }), "range_max must be positive") << bad;
  }
  EXPECT_EQ(problem([](Scan& s) { s.range_max = 1e-3; }), "none");
}

// A goal's kind is one of the four, its position finite and its tolerance finite and not
// negative (0 is a point goal); each defect named.
TEST(ScanFeatures, GoalProblemsAreNamed) {
  for (int kind = 0; kind <= 3; ++kind)
    EXPECT_EQ(goalProblem(kind, 1.0, 2.0, 0.3), nullptr) << kind;
  EXPECT_STREQ(goalProblem(-1, 1.0, 2.0, 0.3), "unknown kind");
  EXPECT_STREQ(goalProblem(4, 1.0, 2.0, 0.3), "unknown kind");
  EXPECT_EQ(goalProblem(1, 1.0, 2.0, 0.0), nullptr);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto& [x, y, tolerance] : {std::tuple{nan, 2.0, 0.3}, std::tuple{1.0, inf, 0.3},
                                        std::tuple{1.0, 2.0, nan}, std::tuple{1.0, 2.0, -0.01}}) {
    EXPECT_STREQ(goalProblem(1, x, y, tolerance), "position or tolerance is not valid")
        << x << " " << y << " " << tolerance;
  }
}

// A pose is usable when all five of its numbers are finite.
TEST(ScanFeatures, APoseWithAnyNumberNotFiniteIsAProblem) {
  EXPECT_EQ(poseProblem(1.0, 2.0, 0.5, 0.1, -0.2), nullptr);
  for (int field = 0; field < 5; ++field) {
    for (const double bad :
         {std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::infinity()}) {
      double v[5] = {1.0, 2.0, 0.5, 0.1, -0.2};
      v[field] = bad;
      EXPECT_STREQ(poseProblem(v[0], v[1], v[2], v[3], v[4]), "pose is not finite") << field;
    }
  }
}

}  // namespace
}  // namespace marblebot::control
