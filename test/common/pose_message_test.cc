#include "common/pose_message.h"

#include <gtest/gtest.h>

#include <cmath>

namespace marblebot {
namespace {

TEST(PoseMessage, AFinitePoseIsTaken) {
  pose2d_t m{};
  m.x = 1.5;
  m.y = -2.0;
  m.theta = 0.25;
  const auto pose = poseFromMessage(m);
  ASSERT_TRUE(pose);
  EXPECT_EQ(pose->x, 1.5);
  EXPECT_EQ(pose->y, -2.0);
  EXPECT_EQ(pose->theta, 0.25);
}

TEST(PoseMessage, ANonFiniteFieldIsRefused) {
  for (int field = 0; field < 3; ++field) {
    for (const double bad : {NAN, INFINITY, -INFINITY}) {
      pose2d_t m{};
      (field == 0 ? m.x : field == 1 ? m.y : m.theta) = bad;
      EXPECT_FALSE(poseFromMessage(m)) << "field " << field << " = " << bad;
    }
  }
}

}  // namespace
}  // namespace marblebot
