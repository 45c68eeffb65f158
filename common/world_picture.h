// A picture of a world for people: walls black, each room its own colour with its label
// at its centroid, the robot's start as a red arrow. Used by docs and the viewer.
#pragma once

#include <functional>
#include <opencv2/core.hpp>
#include <vector>

#include "common/world.h"

namespace marblebot {

// BGR image, about `target_width` pixels wide (each map cell an integer square).
cv::Mat drawWorld(const World& world, int target_width = 1000);

// The pixel of the picture at a world point (for drawing on top of drawWorld).
cv::Point pictureAt(const World& world, const cv::Mat& picture, const Vec2& p);

// A distinct, readable colour for a room label (BGR).
cv::Scalar roomColour(int label);

// The colour of a trail point, from green (fraction 0, the start) to red (1, the end).
cv::Scalar trailColour(double fraction);
// A path over the picture, coloured by trailColour along it (run pictures, the viewer);
// `at` maps a world point to a pixel.
void drawTrail(cv::Mat& picture, const std::vector<Vec2>& path,
               const std::function<cv::Point(const Vec2&)>& at, int thickness = 2);
void drawTrail(const World& world, cv::Mat& picture, const std::vector<Vec2>& path,
               int thickness = 2);
// A marble's radius in picture pixels (at least 3, so that small marbles stay visible).
int marblePixels(const World& world, const cv::Mat& picture);

}  // namespace marblebot
