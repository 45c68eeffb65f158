#include "common/world_picture.h"

#include <gtest/gtest.h>

#include "test/common/world_fixture.h"

namespace marblebot {
namespace {

using WorldPicture = testing::TempWorldDir;

cv::Vec3b bgr(const cv::Scalar& s) { return cv::Vec3b(uchar(s[0]), uchar(s[1]), uchar(s[2])); }

// Each free cell takes its room's colour; walls are dark. A corner of each room is far from
// the label text at the centroid and from the start arrow, so it shows the fill alone.
TEST_F(WorldPicture, FreeCellsTakeTheirRoomsColourAndWallsAreDark) {
  const World world = loadWorld(writeValidWorld());  // 40 x 20 cells, rooms 1 | 2
  const cv::Mat picture = drawWorld(world, 400);     // 10 px a cell
  ASSERT_EQ(picture.cols, 400);
  const auto cellCentre = [](int col, int row) { return cv::Point(col * 10 + 5, row * 10 + 5); };
  EXPECT_EQ(picture.at<cv::Vec3b>(cellCentre(17, 2)), bgr(roomColour(1)));
  EXPECT_EQ(picture.at<cv::Vec3b>(cellCentre(37, 2)), bgr(roomColour(2)));
  EXPECT_NE(bgr(roomColour(1)), bgr(roomColour(2)));
  EXPECT_EQ(picture.at<cv::Vec3b>(cellCentre(20, 2)), cv::Vec3b(30, 30, 30));  // the inner wall
}

}  // namespace
}  // namespace marblebot
