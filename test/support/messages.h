// Plausible messages of tick k at the 10 Hz lidar period, for the test tools that stand in
// for a node: the integration probes (lcm_probe, chain_probe, perception_probe) send them in
// place of the simulator, and the fuzz targets' seed writer (test/fuzz/message_seeds.cc)
// starts the fuzzer from them. A SCAN has the simulated lidar's geometry. Header-only.
#pragma once

#include <cstdint>
#include <marblebot/laser_scan_t.hpp>
#include <marblebot/pose2d_t.hpp>
#include <utility>
#include <vector>

#include "sim/lidar_config.h"

namespace marblebot::test {

inline constexpr std::int64_t kTickUs = 100000;  // the lidar period, 0.1 s

// SCAN of `tick`: the reference lidar's field of view, range limits and mount (its
// defaults, sim::LidarConfig) over as many beams as `ranges` has.
inline laser_scan_t scanMessage(std::int64_t tick, std::vector<float> ranges) {
  sim::LidarConfig lidar;
  lidar.beams = static_cast<int>(ranges.size());
  laser_scan_t scan{};
  scan.utime = tick * kTickUs;
  scan.tick = tick;
  scan.angle_min = static_cast<float>(lidar.angle_min);
  scan.angle_increment = static_cast<float>(lidar.angleIncrement());
  scan.range_min = static_cast<float>(lidar.range_min);
  scan.range_max = static_cast<float>(lidar.range_max);
  scan.mount_x = static_cast<float>(lidar.mount_x);
  scan.mount_y = 0.0f;
  scan.mount_height = static_cast<float>(lidar.mount_height);
  scan.nranges = lidar.beams;
  scan.ranges = std::move(ranges);
  return scan;
}

// POSE_TRUTH (or ODOM) of `tick`: the robot at (x, y), facing +x, driving at `v`.
inline pose2d_t poseMessage(std::int64_t tick, double x = 0.0, double y = 0.0, double v = 0.0) {
  pose2d_t pose{};
  pose.utime = tick * kTickUs;
  pose.tick = tick;
  pose.x = x;
  pose.y = y;
  pose.v = v;
  return pose;
}

}  // namespace marblebot::test
