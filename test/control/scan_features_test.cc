#include "control/scan_features.h"

#include <gtest/gtest.h>

#include <limits>

#include "test/control/synthetic_scan.h"

namespace marblebot::control {
namespace {

using testing::ScanBuilder;

TEST(ScanFeatures, NoReturnsMeanFreeSpaceEverywhere) {
  const ScanFeatureConfig config;
  const ScanFeatures f = extractScanFeatures(ScanBuilder{}.build(), config);
  EXPECT_EQ(f.beams_used, 0);
  EXPECT_EQ(f.obstacle_distance, config.max_range);
  EXPECT_EQ(f.front, config.max_range);
  EXPECT_EQ(f.left_space, config.max_range);
  EXPECT_EQ(f.right_space, config.max_range);
}

TEST(ScanFeatures, NearestObstacleIsMeasuredFromTheRobotCentre) {
  ScanBuilder world;
  world.circles.push_back({{1.0, 1.0}, 0.2});
  const ScanFeatures f = extractScanFeatures(world.build(), {});
  EXPECT_NEAR(f.obstacle_distance, std::sqrt(2.0) - 0.2, 0.02);
  EXPECT_NEAR(f.obstacle_bearing, M_PI / 4, 0.05);
  EXPECT_EQ(f.front, ScanFeatureConfig{}.max_range) << "outside the corridor ahead";
  EXPECT_LT(f.left_space, f.right_space);
}

TEST(ScanFeatures, FrontIsTheCorridorOfTheRobotsWidth) {
  ScanBuilder world;
  world.segments.push_back({{2.0, -0.1}, {2.0, 0.1}});  // narrow post dead ahead
  world.segments.push_back({{1.0, 0.5}, {1.0, 0.9}});   // nearer, but beside the path
  const ScanFeatures f = extractScanFeatures(world.build(), {});
  EXPECT_NEAR(f.front, 2.0, 0.01);
  EXPECT_NEAR(f.obstacle_distance, std::hypot(1.0, 0.5), 0.05);
}

TEST(ScanFeatures, ExcludedCircleBeamsAreNotObstacles) {
  ScanBuilder world;
  world.circles.push_back({{1.5, 0.0}, 0.5});
  world.segments.push_back({{-2.0, -1.0}, {3.0, -1.0}});  // a wall on the right
  const Scan scan = world.build();
  const ScanFeatures with = extractScanFeatures(scan, {});
  const ScanFeatures without = extractScanFeatures(scan, {}, ExcludedCircle{{1.5, 0.0}, 0.65});
  EXPECT_NEAR(with.front, 1.0, 0.01);
  EXPECT_EQ(without.front, ScanFeatureConfig{}.max_range);
  EXPECT_GT(without.beams_excluded, 10);
  EXPECT_NEAR(without.obstacle_distance, 1.0, 0.02) << "the wall is still seen";
  EXPECT_LT(without.obstacle_bearing, -1.2);
}

TEST(ScanFeatures, NanBeamsAreIgnoredAndShortBeamsAreHits) {
  Scan scan = ScanBuilder{}.build();
  scan.ranges[100] = std::numeric_limits<float>::quiet_NaN();
  scan.ranges[99] = 0.01f;  // below range_min: still a hit, at range_min
  const ScanFeatures f = extractScanFeatures(scan, {});
  EXPECT_EQ(f.beams_used, 1);
  EXPECT_NEAR(f.obstacle_distance, 0.2 + 0.08, 0.01);
}

TEST(ScanFeatures, ScanProblemsAreNamed) {
  Scan scan = ScanBuilder{}.build();
  EXPECT_EQ(scanProblem(scan), nullptr);
  scan.angle_increment = 0.0;
  EXPECT_NE(scanProblem(scan), nullptr);
  scan = ScanBuilder{}.build();
  scan.ranges.clear();
  EXPECT_NE(scanProblem(scan), nullptr);
}

}  // namespace
}  // namespace marblebot::control
