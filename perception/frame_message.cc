#include "perception/frame_message.h"

namespace marblebot::perception {

CameraFrame frameFromMessage(const image_t& msg) {
  CameraFrame f;
  f.width = msg.width;
  f.height = msg.height;
  f.row_stride = msg.row_stride;
  f.fx = msg.fx;
  f.fy = msg.fy;
  f.cx = msg.cx;
  f.cy = msg.cy;
  f.mount_x = msg.mount_x;
  f.mount_height = msg.mount_height;
  f.rgb = reinterpret_cast<const std::uint8_t*>(msg.data.data());
  return f;
}

}  // namespace marblebot::perception
