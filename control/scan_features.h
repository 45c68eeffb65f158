// What the fuzzy engine knows about the surroundings, reduced from one lidar sweep:
// the nearest obstacle (distance and bearing from the robot centre), how far the robot
// can drive straight ahead in a corridor of its own width, and how open the space is to
// its left and right. All distances are from the robot centre, in the robot frame.
#pragma once

#include <optional>

#include "common/geometry.h"
#include "control/scan.h"

namespace marblebot::control {

struct ScanFeatureConfig {
  double max_range = 5.0;          // m; features saturate here (farther is "free")
  double front_half_width = 0.30;  // m; corridor ahead: robot half-width 0.14 + margin
  double side_min_angle = 0.35;    // rad; left sector is [min, max], right its mirror
  double side_max_angle = 1.75;    // rad
  double exclude_margin = 0.35;    // m added to the marble radius when excluding beams
};

struct ScanFeatures {
  double obstacle_distance = 0.0;  // m, nearest hit (max_range when there is none)
  double obstacle_bearing = 0.0;   // rad, of that hit; 0 when there is none
  double front = 0.0;              // m, free distance ahead inside the corridor
  double left_space = 0.0;         // m, mean free range over the left sector
  double right_space = 0.0;        // m, mean free range over the right sector
  int beams_used = 0;              // finite hits that counted as obstacles
  int beams_excluded = 0;          // hits on the excluded circle (the goal marble)
};

// A circle in the robot frame whose hits are not obstacles (the marble being collected).
struct ExcludedCircle {
  Vec2 centre = Vec2::Zero();  // robot frame, m
  double radius = 0.0;         // m, margin included
};

ScanFeatures extractScanFeatures(const Scan& scan, const ScanFeatureConfig& config,
                                 const std::optional<ExcludedCircle>& excluded = std::nullopt);

}  // namespace marblebot::control
