// The simulated camera: a pinhole camera rendered by ray casting the Scene on the CPU:
// floor, walls extruded to wall_height in greys, marbles as shaded spheres in their
// colour, with correct occlusion. No display and no GPU.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "common/geometry.h"
#include "sim/scene.h"

namespace marblebot::sim {

struct CameraConfig {
  int width = 320;
  int height = 240;
  double hfov = 1.047;         // rad, horizontal field of view
  double mount_x = 0.2;        // m ahead of the robot centre
  double mount_height = 0.35;  // m above the floor
  double clip_far = 100.0;     // m
  double rate_hz = 10.0;
  std::array<std::uint8_t, 3> marble_colour{0, 0, 204};  // RGB

  // Pinhole intrinsics; the optical axis is the robot's heading, level with the floor.
  double fx() const;
  double fy() const { return fx(); }  // square pixels
  double cx() const { return 0.5 * width; }
  double cy() const { return 0.5 * height; }
};

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // row-major RGB8, stride 3 * width
};

// Per-pixel ground truth of a rendered frame (same size and order as the image), for
// tests and for perception's evaluation.
struct CameraTruth {
  std::vector<float> depth;    // along the optical axis to the surface seen, m; +inf: sky
  std::vector<int> marble_id;  // SceneMarble::id seen at the pixel, -1 where no marble
};

// Renders the view of a robot at `robot` into `image` (resized to the config).
void renderCamera(const Scene& scene, const Pose2D& robot, const CameraConfig& config,
                  RgbImage* image);
// The same, also filling `truth` (when non-null) with depth and marble ids.
void renderCamera(const Scene& scene, const Pose2D& robot, const CameraConfig& config,
                  RgbImage* image, CameraTruth* truth);

}  // namespace marblebot::sim
