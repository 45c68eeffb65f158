// The grid path lengths the room graph measures: against the straight line on open floor
// (never shorter, at most 2.7 % longer), around a wall, and through no corner.
#include "planning/room_paths.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/clearance.h"
#include "test/planning/room_test_support.h"

namespace marblebot::planning {
namespace {

cv::Mat openFloor(int w, int h) { return cv::Mat(h, w, CV_8U, cv::Scalar(1)); }

TEST(RoomPaths, OpenFloorIsWithinTwoPointSevenPercentOfTheStraightLine) {
  const cv::Mat floor = openFloor(101, 101);
  const Pixel from{50, 50};
  std::vector<Pixel> targets;
  for (int k = 0; k <= 50; ++k) targets.push_back({100, 50 + k});  // every angle 0..45°
  const auto lengths = pathLengthsFrom(floor, 0.1, from, targets);
  double worst = 1.0;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const double straight = 0.1 * std::hypot(targets[i].col - from.col, targets[i].row - from.row);
    EXPECT_GE(lengths[i], straight - 1e-9);
    worst = std::max(worst, lengths[i] / straight);
  }
  EXPECT_LE(worst, 1.0 / std::cos(std::atan(0.5) / 2.0) + 1e-9);
  EXPECT_GT(worst, 1.02);  // the bound is nearly reached: the grid is 16-connected, no finer
  // Along the axes, the diagonals and the knight directions the grid is exact.
  const auto exact = pathLengthsFrom(floor, 0.1, from, {{90, 50}, {90, 90}, {90, 70}});
  EXPECT_NEAR(exact[0], 4.0, 1e-9);
  EXPECT_NEAR(exact[1], 0.1 * 40 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(exact[2], 0.1 * std::hypot(40, 20), 1e-9);
}

TEST(RoomPaths, AroundTheEndOfAWall) {
  // A wall from the top down to row 60 at column 50; from (40, 10) to (60, 10) the path
  // goes round its end through a cell centre below it, (50, 61) or lower: at least
  // 2 × |(10, 51)| long. Near the wall's end the no-corner-cutting rule costs more than the
  // 2.7 % of open floor; 5 % bounds it.
  cv::Mat floor = openFloor(101, 101);
  floor(cv::Rect(50, 0, 1, 61)).setTo(0);
  const auto lengths = pathLengthsFrom(floor, 1.0, {40, 10}, {{60, 10}});
  const double round_the_end = 2.0 * std::hypot(10.0, 51.0);
  EXPECT_GE(lengths[0], round_the_end);
  EXPECT_LE(lengths[0], 1.05 * round_the_end);
}

TEST(RoomPaths, NoMoveCutsACorner) {
  // Two walls meeting diagonally: a diagonal or knight move between them would pass
  // through the touching corners.
  cv::Mat floor = openFloor(5, 5);
  floor.at<std::uint8_t>(1, 2) = 0;
  floor.at<std::uint8_t>(2, 1) = 0;
  floor(cv::Rect(0, 3, 5, 2)).setTo(0);
  floor(cv::Rect(3, 0, 2, 5)).setTo(0);
  // (1,1) is enclosed by walls at (2,1), (1,2) except through the diagonal to (2,2).
  const auto lengths = pathLengthsFrom(floor, 1.0, {1, 1}, {{2, 2}, {0, 0}});
  EXPECT_EQ(lengths[0], std::numeric_limits<double>::infinity());
  EXPECT_NEAR(lengths[1], std::sqrt(2.0), 1e-12);
}

TEST(RoomPaths, TheRobotsRadiusClosesNarrowGaps) {
  const auto t = testing::twoRooms(6);  // a 0.6 m doorway
  const GridMap grid = testing::gridFromImage(t.map);
  const cv::Mat clearance = clearanceMetres(grid);
  const Pixel west{30, 27}, east{90, 27};
  EXPECT_TRUE(std::isfinite(pathLengthsFrom(passableCells(clearance, 0.2), 0.1, west, {east})[0]));
  EXPECT_FALSE(
      std::isfinite(pathLengthsFrom(passableCells(clearance, 0.35), 0.1, west, {east})[0]));
  // A start that is not passable reaches nothing.
  EXPECT_FALSE(
      std::isfinite(pathLengthsFrom(passableCells(clearance, 0.2), 0.1, {0, 0}, {east})[0]));
}

// A target off the grid is unreachable (infinite) and touches no memory: the target marks
// are only read for cells on the grid. The others are still measured.
TEST(RoomPaths, ATargetOffTheGridIsUnreachable) {
  const cv::Mat floor = openFloor(5, 5);
  const auto lengths = pathLengthsFrom(floor, 1.0, {1, 1}, {{-1000000, 2}, {3, 1}, {2, 9000000}});
  EXPECT_EQ(lengths[0], std::numeric_limits<double>::infinity());
  EXPECT_NEAR(lengths[1], 2.0, 1e-12);
  EXPECT_EQ(lengths[2], std::numeric_limits<double>::infinity());
}

// The documented contract is clearance >= radius: a cell exactly one robot radius from the
// nearest wall is passable (the robot touches nothing), one a hair closer is not.
TEST(RoomPaths, ACellExactlyOneRadiusFromAWallIsPassable) {
  cv::Mat clearance(1, 3, CV_32F);
  clearance.at<float>(0, 0) = 0.29f;
  clearance.at<float>(0, 1) = std::nextafter(0.29f, 0.0f);
  clearance.at<float>(0, 2) = 1.0f;
  const cv::Mat mask = passableCells(clearance, 0.29f);
  EXPECT_EQ(mask.at<uchar>(0, 0), 1);
  EXPECT_EQ(mask.at<uchar>(0, 1), 0);
  EXPECT_EQ(mask.at<uchar>(0, 2), 1);
}

}  // namespace
}  // namespace marblebot::planning
