// Total least squares line fit in the normal form r = x cos α + y sin α, r ≥ 0.
//
// The seed report's equation 3.10 prints (x−x̄) − (y−ȳ) where the cross product belongs.
// Minimising Σ(x cos α + y sin α − r)² over α for centred coordinates gives
//   α = ½ · atan2(−2 Σ(x−x̄)(y−ȳ), Σ[(y−ȳ)² − (x−x̄)²]),  r = x̄ cos α + ȳ sin α,
// which this file implements from running sums (so growing a line is O(1) per point).
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "common/geometry.h"

namespace marblebot::perception {

struct Line {
  double r = 0.0;          // m, ≥ 0
  double alpha = 0.0;      // rad, (-π, π]
  Vec2 p0 = Vec2::Zero();  // endpoints: first and last support point projected on the line
  Vec2 p1 = Vec2::Zero();
  int npoints = 0;
  double rms = 0.0;     // RMS orthogonal residual, m
  double spread = 0.0;  // sqrt(Σu²), u the positions along the line from the centroid, m

  Vec2 normal() const;
  double length() const { return (p1 - p0).norm(); }
  // Signed orthogonal distance of `p` from the line.
  double distance(const Vec2& p) const;
};

// Running first and second moments of a point set; add/remove in O(1).
class LineAccumulator {
 public:
  void add(const Vec2& p);
  void remove(const Vec2& p);
  int count() const { return n_; }
  // The TLS line (r, α, rms); endpoints are left to the caller. Needs count() ≥ 2.
  Line fit() const;
  // Standard error of α from the residual and the spread along the line (rad).
  double alphaSigma() const;

 private:
  int n_ = 0;
  // Moments relative to the first point added, to keep the sums well conditioned.
  Vec2 ref_ = Vec2::Zero();
  Eigen::Vector2d sum_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d sum_sq_ = Eigen::Matrix2d::Zero();
};

// Fits the points and sets the endpoints from the first and last point.
Line fitLine(std::span<const Vec2> points);

// Normal form with r ≥ 0 and α in (-π, π].
void normalise(double* r, double* alpha);

// The line expressed in another frame: `frame` is the pose of the line's frame in the
// target frame (e.g. the robot pose for robot → world).
Line transformLine(const Line& line, const Pose2D& frame);

}  // namespace marblebot::perception
