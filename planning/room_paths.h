// Shortest path lengths on a grid for a round robot: Dijkstra over the cells where it
// fits, with a 16-neighbourhood (moves of (1,0), (1,1) and (2,1) cells). On open floor a
// length is at most 1 / cos(atan(1/2) / 2) − 1 ≈ 2.7 % above the straight line, and never
// below it: every move is a straight segment between cell centres whose cells are all
// passable.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "common/grid_map.h"

namespace marblebot::planning {

// CV_8U mask of the cells whose clearance (common/clearance.h, metres) is ≥ radius.
cv::Mat passableCells(const cv::Mat& clearance, double radius);

// Lengths in metres (cells × resolution) from `from` to each target over the passable
// cells; +infinity where unreachable, or for all when `from` is not passable. Stops as
// soon as every target is settled.
std::vector<double> pathLengthsFrom(const cv::Mat& passable, double resolution, Pixel from,
                                    const std::vector<Pixel>& targets);

}  // namespace marblebot::planning
