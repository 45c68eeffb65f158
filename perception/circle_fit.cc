#include "perception/circle_fit.h"

#include <Eigen/Dense>
#include <cmath>

namespace marblebot::perception {

std::optional<Circle> fitCircleKasa(std::span<const Vec2> points) {
  if (points.size() < 3) return std::nullopt;
  // Centre the data first: the normal equations are then well conditioned.
  Vec2 mean = Vec2::Zero();
  for (const Vec2& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const Vec2& p : points) {
    const Vec2 d = p - mean;
    const Eigen::Vector3d row(d.x(), d.y(), 1.0);
    a += row * row.transpose();
    b -= row * d.squaredNorm();
  }
  std::optional<Circle> c = solveKasaNormalEquations(a, b, mean);
  if (!c) return std::nullopt;
  c->rms = circleRms(points, c->centre, c->radius);
  if (!std::isfinite(c->rms)) return std::nullopt;
  return c;
}

std::optional<Circle> solveKasaNormalEquations(const Eigen::Matrix3d& a, const Eigen::Vector3d& b,
                                               const Vec2& origin) {
  // Collinear points make `a` singular; LDLT would still return a finite least-squares
  // answer (a huge, meaningless circle), so a vanishing pivot is a degenerate fit.
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(a);
  const Eigen::Vector3d pivots = ldlt.vectorD().cwiseAbs();
  if (!(pivots.minCoeff() > 1e-12 * pivots.maxCoeff())) return std::nullopt;
  const Eigen::Vector3d sol = ldlt.solve(b);
  if (!sol.allFinite()) return std::nullopt;
  const Vec2 centre(-0.5 * sol(0), -0.5 * sol(1));
  const double r2 = centre.squaredNorm() - sol(2);
  if (!(r2 > 0.0)) return std::nullopt;
  Circle c;
  c.centre = centre + origin;
  c.radius = std::sqrt(r2);
  return c;
}

double circleRms(std::span<const Vec2> points, const Vec2& centre, double radius) {
  double ss = 0.0;
  for (const Vec2& p : points) {
    const double d = (p - centre).norm() - radius;
    ss += d * d;
  }
  return points.empty() ? 0.0 : std::sqrt(ss / static_cast<double>(points.size()));
}

Circle refineCircle(std::span<const Vec2> points, Circle start, double fixed_radius,
                    int iterations) {
  Circle c = start;
  const bool fixed = fixed_radius > 0.0;
  if (fixed) c.radius = fixed_radius;
  for (int it = 0; it < iterations; ++it) {
    // Residual e_i = ‖p_i − c‖ − r; Jacobian wrt (cx, cy[, r]) = (−u_i, [−1]).
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jte = Eigen::Vector3d::Zero();
    for (const Vec2& p : points) {
      const Vec2 d = p - c.centre;
      const double dist = d.norm();
      if (dist < 1e-12) continue;
      const Vec2 u = d / dist;
      const Eigen::Vector3d j(-u.x(), -u.y(), -1.0);
      const double e = dist - c.radius;
      jtj += j * j.transpose();
      jte += j * e;
    }
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    if (fixed) {
      const Eigen::Vector2d s2 = jtj.topLeftCorner<2, 2>().ldlt().solve(jte.head<2>());
      step.head<2>() = s2;
    } else {
      step = jtj.ldlt().solve(jte);
    }
    if (!step.allFinite()) break;
    c.centre -= step.head<2>();
    if (!fixed) c.radius -= step(2);
    if (step.norm() < 1e-7) break;
  }
  c.rms = circleRms(points, c.centre, c.radius);
  return c;
}

}  // namespace marblebot::perception
