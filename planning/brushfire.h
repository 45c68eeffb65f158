// The brushfire distance map: for every free cell, how far the nearest wall is (OpenCV's
// exact Euclidean distance transform, common/clearance.h), with the lookups and the
// clearance-bounded line-of-sight test every planner here shares.
#pragma once

#include <opencv2/core.hpp>

#include "common/geometry.h"
#include "common/grid_map.h"

namespace marblebot::planning {

class Brushfire {
 public:
  explicit Brushfire(const GridMap& map);

  const GridMap& map() const { return map_; }
  // CV_32F, metres from a free cell's centre to the nearest non-free cell's edge.
  const cv::Mat& clearance() const { return clearance_; }
  double at(Pixel p) const { return map_.contains(p) ? clearance_.at<float>(p.row, p.col) : 0.0; }
  double at(const Vec2& world) const { return at(map_.worldToPixel(world)); }

  // The smallest clearance along segment a-b, sampled every quarter cell (the cells a
  // segment crosses are all visited), stopping early once below `stop_below`.
  double segmentClearance(const Vec2& a, const Vec2& b, double stop_below = -1.0) const;
  bool segmentClear(const Vec2& a, const Vec2& b, double clearance) const {
    return segmentClearance(a, b, clearance) >= clearance;
  }
  // The smallest clearance along a polyline.
  double pathClearance(const std::vector<Vec2>& path) const;

 private:
  GridMap map_;
  cv::Mat clearance_;
};

}  // namespace marblebot::planning
