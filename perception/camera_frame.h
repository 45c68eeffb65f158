// A camera frame as image_t carries it, without the LCM: the pinhole intrinsics, the mount
// and the pixels.
#pragma once

#include <cstdint>

namespace marblebot::perception {

struct CameraFrame {
  int width = 0;
  int height = 0;
  int row_stride = 0;  // bytes
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;
  double mount_x = 0.2;               // m, robot frame
  double mount_height = 0.35;         // m above the floor
  const std::uint8_t* rgb = nullptr;  // RGB8, row_stride × height bytes
};

}  // namespace marblebot::perception
