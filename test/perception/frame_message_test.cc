#include "perception/frame_message.h"

#include <gtest/gtest.h>

namespace marblebot::perception {
namespace {

TEST(FrameMessage, EveryFieldAndThePixelsComeAcross) {
  image_t m{};
  m.width = 4;
  m.height = 3;
  m.row_stride = 12;
  m.fx = 277.f;
  m.fy = 278.f;
  m.cx = 2.f;
  m.cy = 1.5f;
  m.mount_x = 0.25f;  // away from CameraFrame's defaults (0.2, 0.35), so a field left out shows
  m.mount_height = 0.4f;
  m.size = 36;
  for (int i = 0; i < 36; ++i) m.data.push_back(static_cast<std::uint8_t>(i));
  const CameraFrame f = frameFromMessage(m);
  EXPECT_EQ(f.width, 4);
  EXPECT_EQ(f.height, 3);
  EXPECT_EQ(f.row_stride, 12);
  EXPECT_FLOAT_EQ(f.fx, 277.f);
  EXPECT_FLOAT_EQ(f.fy, 278.f);
  EXPECT_FLOAT_EQ(f.cx, 2.f);
  EXPECT_FLOAT_EQ(f.cy, 1.5f);
  EXPECT_FLOAT_EQ(f.mount_x, 0.25f);
  EXPECT_FLOAT_EQ(f.mount_height, 0.4f);
  // A view of the message's bytes, not a copy.
  EXPECT_EQ(f.rgb, reinterpret_cast<const std::uint8_t*>(m.data.data()));
}

}  // namespace
}  // namespace marblebot::perception
