// What segmentation counts as floor: free cells, and furniture, each rule on its bound and
// one cell past it (planning/segmentation.h).
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <utility>
#include <vector>

#include "planning/segmentation.h"

namespace marblebot::planning {
namespace {

constexpr int kCols = 40, kRows = 30;

// A free 40 × 30 mask (1 m² cells) with the given cells (col, row) blocked.
cv::Mat freeMaskWith(const std::vector<std::pair<int, int>>& blocked) {
  cv::Mat mask(kRows, kCols, CV_8U, cv::Scalar(1));
  for (const auto& [c, r] : blocked) mask.at<std::uint8_t>(r, c) = 0;
  return mask;
}

std::vector<std::pair<int, int>> box(int col, int row, int w, int h) {
  std::vector<std::pair<int, int>> cells;
  for (int r = row; r < row + h; ++r) {
    for (int c = col; c < col + w; ++c) cells.emplace_back(c, r);
  }
  return cells;
}

// Whether the island's cells all became floor (they are furniture); checks that no other
// cell changed.
bool isFurniture(const std::vector<std::pair<int, int>>& island, double max_area = 8.0) {
  const cv::Mat mask = freeMaskWith(island);
  const cv::Mat floor = floorMask(mask, 1.0, max_area);
  EXPECT_EQ(floor.type(), CV_8U);
  int floored = 0;
  for (const auto& [c, r] : island) floored += floor.at<std::uint8_t>(r, c) == 1;
  EXPECT_TRUE(floored == 0 || floored == static_cast<int>(island.size())) << "part of one island";
  EXPECT_EQ(cv::countNonZero(floor != mask), floored) << "only the island's cells change";
  return floored > 0;
}

TEST(FloorMask, ABoxAwayFromTheEdgesIsFurniture) {
  EXPECT_TRUE(isFurniture(box(10, 10, 2, 2)));
  EXPECT_TRUE(isFurniture(box(1, 1, 2, 2)));  // one cell in from the north-west corner
  EXPECT_TRUE(isFurniture(box(kCols - 3, kRows - 3, 2, 2)));  // and from the south-east one
}

TEST(FloorMask, AnIslandTouchingAnEdgeIsWall) {
  EXPECT_FALSE(isFurniture(box(0, 10, 2, 2)));          // west
  EXPECT_FALSE(isFurniture(box(10, 0, 2, 2)));          // north
  EXPECT_FALSE(isFurniture(box(kCols - 2, 10, 2, 2)));  // east
  EXPECT_FALSE(isFurniture(box(10, kRows - 2, 2, 2)));  // south
}

TEST(FloorMask, AtMostTheLargestFurnitureArea) {
  EXPECT_TRUE(isFurniture(box(10, 10, 2, 4), 8.0));  // 8 m²
  EXPECT_FALSE(isFurniture(box(10, 10, 2, 4), 7.99));
  EXPECT_FALSE(isFurniture(box(10, 10, 3, 3), 8.0));  // 9 m²
}

TEST(FloorMask, AtMostTwoAndAHalfTimesLongerThanWide) {
  EXPECT_TRUE(isFurniture(box(10, 10, 5, 2), 20.0));   // 5 : 2
  EXPECT_FALSE(isFurniture(box(10, 10, 6, 2), 20.0));  // 6 : 2, a stretch of wall
  EXPECT_TRUE(isFurniture(box(10, 10, 2, 5), 20.0));
  EXPECT_FALSE(isFurniture(box(10, 10, 2, 6), 20.0));
}

TEST(FloorMask, AtLeastHalfItsBoundingBox) {
  // A diagonal V of three cells fills half of its 3 × 2 box; a diagonal of three plus one
  // corner, four of a 3 × 3 box, fills less.
  EXPECT_TRUE(isFurniture({{10, 10}, {11, 11}, {12, 10}}));
  EXPECT_FALSE(isFurniture({{10, 10}, {11, 11}, {12, 12}, {10, 12}}));
  // With the fifth cell (an X) it fills more than half again.
  EXPECT_TRUE(isFurniture({{10, 10}, {11, 11}, {12, 12}, {10, 12}, {12, 10}}));
}

}  // namespace
}  // namespace marblebot::planning
