// Clearance: how far each free cell is from the nearest cell that is not free, by
// OpenCV's exact Euclidean distance transform. Used for spawning marbles, checking that
// they fit, and keeping planned paths off walls.
#pragma once

#include <opencv2/core.hpp>

#include "common/grid_map.h"

namespace marblebot {

// CV_32F image of the grid's size: for each free cell, the distance in metres from its
// centre to the nearest edge of a non-free cell (centre distance − resolution / 2);
// 0 on non-free cells. Outside the image counts as wall.
cv::Mat clearanceMetres(const GridMap& grid);

// Clearance at a world point (nearest cell), 0 outside the image.
double clearanceAt(const cv::Mat& clearance, const GridMap& grid, const Vec2& world);

}  // namespace marblebot
