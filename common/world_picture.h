// A picture of a world for people: walls black, each room its own colour with its label
// at its centroid, the robot's start as a red arrow. Used by docs and the viewer.
#pragma once

#include <opencv2/core.hpp>

#include "common/world.h"

namespace marblebot {

// BGR image, about `target_width` pixels wide (each map cell an integer square).
cv::Mat drawWorld(const World& world, int target_width = 1000);

// The pixel of the picture at a world point (for drawing on top of drawWorld).
cv::Point pictureAt(const World& world, const cv::Mat& picture, const Vec2& p);

// A distinct, readable colour for a room label (BGR).
cv::Scalar roomColour(int label);

}  // namespace marblebot
