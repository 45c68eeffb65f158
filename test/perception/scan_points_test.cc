#include "perception/scan_points.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "synthetic.h"

namespace marblebot::perception {
namespace {

using testing::makeScan;
using testing::SyntheticWorld;
using testing::Wall;

TEST(ScanPoints, DropsNoReturnsAndNonFinite) {
  Scan scan;
  scan.angle_min = -0.1;
  scan.angle_increment = 0.1;
  scan.range_min = 0.1;
  scan.range_max = 10;
  scan.ranges = {1.0f, std::numeric_limits<float>::infinity(), std::nanf(""), 0.05f, 11.0f, 2.0f};
  const auto points = scanPoints(scan, Pose2D{});
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].beam, 0);
  EXPECT_EQ(points[1].beam, 5);
}

// The beams that saw nothing: +inf and readings beyond range_max; NaN (no reading) and a
// reading below range_min are not an open view.
TEST(ScanPoints, NoReturnAnglesAreTheOpenBeams) {
  Scan scan;
  scan.angle_min = -0.1;
  scan.angle_increment = 0.1;
  scan.range_min = 0.1;
  scan.range_max = 10;
  scan.ranges = {1.0f, std::numeric_limits<float>::infinity(), std::nanf(""), 0.05f, 11.0f, 10.0f};
  const auto angles = noReturnAngles(scan);
  ASSERT_EQ(angles.size(), 2u);
  EXPECT_NEAR(angles[0], 0.0, 1e-12);
  EXPECT_NEAR(angles[1], 0.3, 1e-12);
}

TEST(ScanPoints, RobotAndWorldFrames) {
  Scan scan;
  scan.angle_min = std::numbers::pi / 2;  // one beam straight left
  scan.angle_increment = 0.01;
  scan.range_min = 0.1;
  scan.range_max = 10;
  scan.mount = Vec2(0.2, 0.0);
  scan.ranges = {2.0f};
  const Pose2D robot{1.0, 2.0, std::numbers::pi / 2};  // facing north
  const auto points = scanPoints(scan, robot);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_NEAR(points[0].robot.x(), 0.2, 1e-9);
  EXPECT_NEAR(points[0].robot.y(), 2.0, 1e-6);
  // Robot frame x is north, y is west: the point is 0.2 north and 2 west of the robot.
  EXPECT_NEAR(points[0].world.x(), -1.0, 1e-6);
  EXPECT_NEAR(points[0].world.y(), 2.2, 1e-6);
}

TEST(ScanPoints, SplitsAtAngleGapsOfTheSeedRule) {
  SyntheticWorld world{{{{3, -20}, {3, 20}}}, {}};
  Scan scan = makeScan(world, Pose2D{});
  // Beams 100..109 see the wall continuously; dropping beam 105 leaves a gap of 2 spacings.
  scan.ranges[105] = std::numeric_limits<float>::infinity();
  const auto points = scanPoints(scan, Pose2D{});
  const auto segments = splitSegments(points, scan.angle_increment);
  int boundaries_at_105 = 0;
  for (const auto& s : segments) boundaries_at_105 += s.front().beam == 106;
  EXPECT_EQ(boundaries_at_105, 1);
  // One missing beam, one extra segment (a wall seen without gaps is one segment).
  SyntheticWorld closed{
      {{{3, -20}, {3, 20}}, {{-20, 3}, {3, 3}}, {{-20, -3}, {3, -3}}, {{-3, -20}, {-3, 20}}}, {}};
  Scan full = makeScan(closed, Pose2D{});
  EXPECT_EQ(splitSegments(scanPoints(full, Pose2D{}), full.angle_increment).size(), 1u);
  full.ranges[50] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(splitSegments(scanPoints(full, Pose2D{}), full.angle_increment).size(), 2u);
}

TEST(ScanPoints, SplitsAtRangeJumps) {
  // A short wall in front of a far one: the range jumps at both its ends.
  SyntheticWorld world{{{{2, -0.5}, {2, 0.5}}, {{6, -20}, {6, 20}}}, {}};
  const Scan scan = makeScan(world, Pose2D{});
  const auto segments = splitSegments(scanPoints(scan, Pose2D{}), scan.angle_increment);
  EXPECT_EQ(segments.size(), 3u);
}

}  // namespace
}  // namespace marblebot::perception
