// The simulated lidar's parameters, defaulting to the reference robot's (200 beams over
// about 260°, ../shared/reference-worlds/README.md). Header-only and dependency-free, so
// tests and tools that build scans of this lidar take its geometry from here instead of
// writing the numbers out again.
#pragma once

namespace marblebot::sim {

struct LidarConfig {
  int beams = 200;
  double angle_min = -2.26889;  // rad
  double angle_max = 2.268899;  // rad
  double range_min = 0.08;      // m
  double range_max = 10.0;      // m
  double mount_x = 0.2;         // m ahead of the robot centre
  double mount_height = 0.4;    // m above the floor
  double noise_sigma = 0.01;    // m, Gaussian; 0 = exact
  double rate_hz = 10.0;

  double angleIncrement() const { return (angle_max - angle_min) / (beams - 1); }
};

}  // namespace marblebot::sim
