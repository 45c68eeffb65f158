// Circle fits for lidar arcs: Kåsa's algebraic fit (linear least squares on
// x² + y² + D x + E y + F = 0), then Gauss–Newton on the geometric distance, either with a
// free radius or with the radius held at a known value (the marble's section).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <span>

#include "common/geometry.h"

namespace marblebot::perception {

struct Circle {
  Vec2 centre = Vec2::Zero();
  double radius = 0.0;
  double rms = 0.0;  // RMS geometric residual |‖p − c‖ − radius|, m
};

// Solves Kåsa's normal equations a·[D E F]ᵀ = b (point coordinates taken relative to
// `origin`) for the circle, in world coordinates; nullopt when degenerate. rms is left 0.
// `solution`, when given, receives [D E F] (zero when degenerate).
std::optional<Circle> solveKasaNormalEquations(const Eigen::Matrix3d& a, const Eigen::Vector3d& b,
                                               const Vec2& origin,
                                               Eigen::Vector3d* solution = nullptr);

// Kåsa fit; nullopt for fewer than 3 points or collinear points.
std::optional<Circle> fitCircleKasa(std::span<const Vec2> points);

// Geometric refinement from `start`: free radius, or fixed at `fixed_radius` when > 0.
Circle refineCircle(std::span<const Vec2> points, Circle start, double fixed_radius = 0.0,
                    int iterations = 8);

// RMS geometric residual of the points against a circle.
double circleRms(std::span<const Vec2> points, const Vec2& centre, double radius);

}  // namespace marblebot::perception
