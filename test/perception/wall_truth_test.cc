// True wall lines from the map (tools/eval/wall_truth.h).
#include "tools/eval/wall_truth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace marblebot::perception::eval {
namespace {

// An image (255 free, 0 wall) as a grid with the given resolution, origin (0, 0).
GridMap gridOf(const cv::Mat& image, double resolution) {
  std::vector<Cell> cells;
  for (int row = 0; row < image.rows; ++row)
    for (int col = 0; col < image.cols; ++col)
      cells.push_back(image.at<std::uint8_t>(row, col) > 127 ? Cell::kFree : Cell::kOccupied);
  return GridMap(image.cols, image.rows, resolution, Vec2(0, 0), cells);
}

// The wall whose line is closest in direction and offset to r, alpha (world frame).
const MapWall* closest(const WallTruth& truth, double r, double alpha) {
  const MapWall* best = nullptr;
  double best_score = INFINITY;
  for (const MapWall& w : truth.walls()) {
    const double score = std::abs(w.line.r - r) + std::abs(angleDiff(w.line.alpha, alpha));
    if (score < best_score) best = &w, best_score = score;
  }
  return best;
}

TEST(WallTruth, AnAxisAlignedRoomHasFourExactWalls) {
  cv::Mat image(40, 60, CV_8U, cv::Scalar(0));
  image(cv::Rect(5, 5, 50, 30)).setTo(255);  // free x 0.5..5.5, y 0.5..3.5 (rows 5..34)
  const WallTruth truth(gridOf(image, 0.1));
  ASSERT_EQ(truth.walls().size(), 4u);
  for (const MapWall& w : truth.walls()) EXPECT_NEAR(w.max_error, 0.0, 1e-9);
  const MapWall* x05 = nullptr;  // the wall x = 0.5 (normal form r = 0.5, α = 0)
  for (const MapWall& w : truth.walls())
    if (std::abs(std::cos(w.line.alpha)) > 0.999 && std::abs(w.line.r - 0.5) < 1e-9) x05 = &w;
  ASSERT_NE(x05, nullptr);
  EXPECT_NEAR(x05->line.alpha, 0.0, 1e-9);
  EXPECT_EQ(x05->faces, 30);
  EXPECT_NEAR(x05->line.length(), 3.0, 1e-9);
}

TEST(WallTruth, ADiagonalWallIsOneLineWithinTheBound) {
  // 0.05 m cells; a wall 0.3 m thick from (1, 1) to (8, 5.5) m: its two sides are straight
  // staircases at atan(4.5 / 7) = 32.7°.
  cv::Mat image(140, 200, CV_8U, cv::Scalar(255));
  cv::line(image, cv::Point(20, 140 - 20), cv::Point(160, 140 - 110), cv::Scalar(0), 6, cv::LINE_8);
  const GridMap grid = gridOf(image, 0.05);
  const WallTruth truth(grid);
  EXPECT_NEAR(truth.tolerance(), 0.03, 1e-12);
  const double direction = std::atan2(4.5, 7.0);
  int long_sides = 0;
  auto inside = [](const Vec2& p) {  // off the image border (outside the image is wall)
    return p.x() > 0.3 && p.x() < 9.7 && p.y() > 0.3 && p.y() < 6.7;
  };
  for (const MapWall& w : truth.walls()) {
    if (w.line.length() < 5.0 || !inside(w.line.p0) || !inside(w.line.p1)) continue;
    ++long_sides;
    // Normal ⟂ the wall's direction, the whole side within the error bound.
    EXPECT_NEAR(std::abs(std::sin(w.line.alpha - direction)), 1.0, std::sin(0.5 * M_PI / 180))
        << "alpha " << w.line.alpha << " r " << w.line.r << " length " << w.line.length()
        << " faces " << w.faces << " error " << w.max_error;
    EXPECT_LE(w.max_error, truth.tolerance());
    EXPECT_GT(w.faces, 150);
  }
  EXPECT_EQ(long_sides, 2) << "each side of the wall is one line";
  // A hit on a face of the side goes to that side's wall.
  int hits_on_long = 0, hits = 0;
  for (int col = 40; col < 140; col += 7) {
    for (int row = 0; row + 1 < grid.height(); ++row) {
      const Pixel above{col, row}, below{col, row + 1};
      if (grid.at(above) == Cell::kFree && grid.at(below) != Cell::kFree) {
        // The face between them: y on the grid line, x in the middle of the column.
        const Vec2 hit((col + 0.5) * 0.05, (grid.height() - row - 1) * 0.05);
        const auto id = truth.wallOfHit(hit);
        ++hits;
        if (id && truth.walls()[static_cast<std::size_t>(*id)].line.length() > 5.0) ++hits_on_long;
        break;
      }
    }
  }
  EXPECT_GT(hits, 10);
  EXPECT_EQ(hits_on_long, hits);
}

TEST(WallTruth, AOneCellStepSplitsAWall) {
  // y = 2 m for x < 3 m, then y = 2.1 m: a 0.1 m step at 0.1 m cells.
  cv::Mat image(40, 60, CV_8U, cv::Scalar(255));
  image(cv::Rect(0, 0, 30, 20)).setTo(0);  // rows 0..19: y 2..4 m, x 0..3
  image(cv::Rect(30, 0, 30, 19)).setTo(0);
  const WallTruth truth(gridOf(image, 0.1));
  const MapWall* low = closest(truth, 2.0, 0.5 * M_PI);
  const MapWall* high = closest(truth, 2.1, 0.5 * M_PI);
  ASSERT_NE(low, high);
  EXPECT_NEAR(low->line.r, 2.0, 1e-9);
  EXPECT_NEAR(high->line.r, 2.1, 1e-9);
}

TEST(WallTruth, NoWallAtAVertexOrInsideACell) {
  cv::Mat image(40, 60, CV_8U, cv::Scalar(0));
  image(cv::Rect(5, 5, 50, 30)).setTo(255);
  const WallTruth truth(gridOf(image, 0.1));
  EXPECT_TRUE(truth.wallOfHit(Vec2(0.5, 2.05)));    // on the face x = 0.5
  EXPECT_FALSE(truth.wallOfHit(Vec2(0.5, 3.5)));    // the corner vertex
  EXPECT_FALSE(truth.wallOfHit(Vec2(0.55, 2.05)));  // inside a cell
  EXPECT_FALSE(truth.wallOfHit(Vec2(2.0, 2.0)));    // a grid vertex in free space
  EXPECT_FALSE(truth.wallOfHit(Vec2(2.0, 2.05)));   // a face between two free cells
}

}  // namespace
}  // namespace marblebot::perception::eval
