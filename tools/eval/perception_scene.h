// Scenes for the perception evaluation, rendered by the simulator's own sensor code
// (sim/lidar.h, sim/camera.h): free-space sampling, marbles placed by the simulator's
// spawner plus a few near the robot, and one pose's sensor data with its ground truth.
#pragma once

#include <opencv2/core.hpp>
#include <random>
#include <vector>

#include "common/world.h"
#include "perception/camera_marbles.h"
#include "perception/scan_points.h"
#include "sim/camera.h"
#include "sim/lidar.h"
#include "sim/scene.h"
#include "tools/eval/free_space.h"
#include "tools/eval/perception_truth.h"

namespace marblebot::perception::eval {

// The world's marbles placed by the simulator's spawner (kept clear of `robot` instead of
// the world's start), then `extra_near` more within 8 m of the robot, half of them
// against a wall, so every pose has something to find.
std::vector<sim::SceneMarble> placeMarbles(const World& world, const FreeSpace& free,
                                           std::mt19937_64& rng, const Pose2D& robot,
                                           int extra_near);

sim::Scene sceneOf(const World& world, const std::vector<sim::SceneMarble>& marbles);
CameraFrame toFrame(const sim::CameraConfig& camera, const sim::RgbImage& image);

// One pose's sensor data and what its noise-free sweep and the renderer saw; without
// `render_camera` the image stays empty (the lidar draws do not depend on it).
struct PoseData {
  Scan scan;  // with noise
  HitTruth hits;
  sim::RgbImage image;
  std::map<int, int> marble_pixels;  // marble id → pixels of it in the frame
};
PoseData renderPose(const World& world, const WallTruth& walls,
                    const std::vector<sim::SceneMarble>& marbles, const Pose2D& pose,
                    const sim::LidarConfig& lidar, const sim::CameraConfig& camera,
                    std::uint64_t noise_seed, bool render_camera = true);

}  // namespace marblebot::perception::eval
