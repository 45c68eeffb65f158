// Pictures of the perception evaluation: one pose's scan with lines and marbles over the
// world, and a camera frame with the fitted outlines.
#pragma once

#include <string>
#include <vector>

#include "common/world.h"
#include "perception/camera_marbles.h"
#include "perception/lidar_marbles.h"
#include "perception/line_fit.h"
#include "perception/scan_points.h"
#include "sim/camera.h"
#include "sim/scene.h"

namespace marblebot::perception::eval {

// The map around the robot (grey walls), scan points (black), lines (blue), true marbles
// (green) and lidar detections (red).
void drawScanPicture(const World& world, const Pose2D& pose, const Scan& scan,
                     const std::vector<Line>& lines, const std::vector<LidarMarble>& found,
                     const std::vector<sim::SceneMarble>& truth, const std::string& path);

// The frame upscaled 2×, yellow the fitted outline and its distance.
void drawCameraPicture(const sim::RgbImage& image, const std::vector<CameraMarble>& found,
                       const std::string& path);

// The table's chart: every pooled ratio of perception_eval.csv (`csv`), one bar per noise σ,
// through tools/plot (common/plot.h). False when no chart could be drawn (said on stderr).
bool drawScoresChart(const std::string& csv, const std::vector<double>& noises,
                     const std::string& png);

}  // namespace marblebot::perception::eval
