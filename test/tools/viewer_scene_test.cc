// The viewer's scene: messages folded into world-frame values and the status line; and
// its painter's map geometry agreeing with common/world_picture.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "common/world_picture.h"
#include "tools/viewer/draw.h"
#include "tools/viewer/scene.h"

namespace marblebot::viewer {
namespace {

pose2d_t pose(double x, double y, double theta, std::int64_t utime) {
  pose2d_t p{};
  p.x = x;
  p.y = y;
  p.theta = theta;
  p.utime = utime;
  return p;
}

TEST(ViewerScene, TrailKeepsAPointPerStepAndTheNewestTime) {
  SceneBuilder b;
  b.onPose(pose(0, 0, 0, 100000));
  b.onPose(pose(0.01, 0, 0, 200000));  // closer than kTrailStep: not a new point
  b.onPose(pose(0.2, 0, 0, 300000));
  EXPECT_EQ(b.scene().trail.size(), 2u);
  EXPECT_EQ(b.scene().first_utime, 100000);
  EXPECT_EQ(b.scene().sim_utime, 300000);
}

TEST(ViewerScene, RobotFrameDataGoToTheWorldFrame) {
  SceneBuilder b;
  b.onPose(pose(1, 2, std::numbers::pi / 2, 0));
  line_list_t lines{};
  lines.frame = line_list_t::FRAME_ROBOT;
  line_t l{};
  l.x0 = 1;
  l.x1 = 2;
  lines.lines = {l};
  lines.nlines = 1;
  b.onLines(lines);
  ASSERT_EQ(b.scene().lines.size(), 1u);
  EXPECT_NEAR(b.scene().lines[0].a.x(), 1.0, 1e-9);  // 1 m ahead of a robot facing north
  EXPECT_NEAR(b.scene().lines[0].a.y(), 3.0, 1e-9);

  laser_scan_t scan{};
  scan.angle_min = 0;
  scan.angle_increment = 0.1f;
  scan.ranges = {2.0f, std::numeric_limits<float>::infinity()};
  scan.nranges = 2;
  b.onScan(scan);
  ASSERT_EQ(b.scene().rays.size(), 1u) << "a beam with no return is not drawn";
  EXPECT_NEAR(b.scene().rays[0].b.y(), 4.0, 1e-6);
}

TEST(ViewerScene, StatusLineSaysTimeMarblesRoomAndState) {
  SceneBuilder b;
  b.onPose(pose(0, 0, 0, 12345678));
  marble_event_t e{};
  e.collected = true;
  e.total = 2;
  e.utime = 12000000;
  b.onMarbleEvent(e);
  mission_status_t m{};
  m.state = "searching";
  m.current_room = 2;
  b.onMission(m);
  EXPECT_EQ(statusLine(b.scene()), "12.3 s | marbles 1/2 | room 2 | searching");
}

TEST(ViewerPainter, MapViewAgreesWithTheWorldPicture) {
  const World world = loadWorld(std::string(MARBLEBOT_SOURCE_DIR) + "/worlds/smallworld.yaml");
  const Painter painter = Painter::forWorld(world, 900);
  const cv::Mat picture = drawWorld(world, 900);
  EXPECT_EQ(painter.mapArea().size(), picture.size());
  for (const Vec2& p : {Vec2(-4.0, 1.5), Vec2(0.0, 0.0), Vec2(6.5, -4.5)}) {
    EXPECT_EQ(painter.view().at(p), pictureAt(world, picture, p)) << p.transpose();
  }
  const Scene empty;
  EXPECT_EQ(painter.frame(empty).size(), painter.frameSize());
  EXPECT_EQ(painter.summary(empty).size(), painter.frameSize());
}

}  // namespace
}  // namespace marblebot::viewer
