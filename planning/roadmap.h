// The brushfire roadmap: the skeleton (Zhang–Suen thinning, OpenCV ximgproc) of the cells
// where the robot fits, a discrete generalised Voronoi graph that runs along the middle
// of every corridor and doorway, as the seed's brushfire planner used. A route joins the
// start to its nearest skeleton cell, runs along the skeleton, and leaves it for the goal.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "planning/brushfire.h"

namespace marblebot::planning {

class Roadmap {
 public:
  Roadmap(const Brushfire& brushfire, double robot_radius);

  // Interior points (world) of the route from s to g, both excluded; none when no route.
  std::optional<std::vector<Vec2>> route(Pixel s, Pixel g) const;
  // CV_8U, 255 on skeleton cells.
  const cv::Mat& skeleton() const { return skeleton_; }

 private:
  // Breadth-first over allowed cells from `from` to the nearest skeleton cell, inclusive.
  std::vector<Pixel> toSkeleton(Pixel from) const;
  // A* over skeleton cells only.
  std::vector<Pixel> alongSkeleton(Pixel a, Pixel b) const;

  const Brushfire& brushfire_;
  cv::Mat allowed_;
  cv::Mat skeleton_;
};

}  // namespace marblebot::planning
