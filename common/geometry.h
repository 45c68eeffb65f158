// Planar geometry: poses, frame transforms and angle wrapping.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <numbers>

namespace marblebot {

using Vec2 = Eigen::Vector2d;

// Wraps an angle to (-pi, pi].
double wrapAngle(double angle);

// A pose in the plane: position (x, y) and heading theta, counter-clockwise from +x.
struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  Vec2 position() const { return {x, y}; }
};

// a ⊕ b: b expressed in a's frame, returned in a's parent frame.
Pose2D compose(const Pose2D& a, const Pose2D& b);
// The pose p⁻¹ such that compose(p, p⁻¹) is the identity.
Pose2D inverse(const Pose2D& p);
// A point given in the frame of `frame`, expressed in the parent frame.
Vec2 toParent(const Pose2D& frame, const Vec2& local);
// A point given in the parent frame, expressed in the frame of `frame`.
Vec2 toLocal(const Pose2D& frame, const Vec2& parent);
// Heading difference b − a, wrapped to (-pi, pi].
double angleDiff(double a, double b);

}  // namespace marblebot
