#include "perception/circle_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace marblebot::perception {
namespace {

// Solves the symmetric positive semi-definite system a x = b by Cholesky, written out for
// 3 × 3 (the Kåsa and Gauss–Newton normal equations, solved thousands of times a sweep,
// where Eigen's general LDLT with pivoting costs more than the rest of the fit); false
// when a pivot vanishes (relative to the largest diagonal entry) or x is not finite.
bool solveSymmetric3(const Eigen::Matrix3d& a, const Eigen::Vector3d& b, Eigen::Vector3d* x) {
  const double scale = std::max({a(0, 0), a(1, 1), a(2, 2)});
  const double tiny = 1e-12 * scale;
  const double d0 = a(0, 0);
  if (!(d0 > tiny)) return false;
  const double l10 = a(1, 0) / d0, l20 = a(2, 0) / d0;
  const double d1 = a(1, 1) - l10 * a(1, 0);
  if (!(d1 > tiny)) return false;
  const double l21 = (a(2, 1) - l20 * a(1, 0)) / d1;
  const double d2 = a(2, 2) - l20 * a(2, 0) - l21 * l21 * d1;
  if (!(d2 > tiny)) return false;
  // L D Lᵀ x = b: forward, diagonal, backward.
  const double y0 = b(0), y1 = b(1) - l10 * y0, y2 = b(2) - l20 * y0 - l21 * y1;
  (*x)(2) = y2 / d2;
  (*x)(1) = y1 / d1 - l21 * (*x)(2);
  (*x)(0) = y0 / d0 - l10 * (*x)(1) - l20 * (*x)(2);
  return x->allFinite();
}

// The same for 2 × 2 (the fixed-radius fit).
bool solveSymmetric2(const Eigen::Matrix2d& a, const Eigen::Vector2d& b, Eigen::Vector2d* x) {
  const double det = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0);
  if (!(det > 1e-12 * std::max(a(0, 0), a(1, 1)) * std::max(a(0, 0), a(1, 1)))) return false;
  (*x)(0) = (a(1, 1) * b(0) - a(0, 1) * b(1)) / det;
  (*x)(1) = (a(0, 0) * b(1) - a(1, 0) * b(0)) / det;
  return x->allFinite();
}

}  // namespace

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
                                               const Vec2& origin, Eigen::Vector3d* solution) {
  if (solution) solution->setZero();
  // Collinear points make `a` singular; a least-squares solver would still return a
  // finite answer (a huge, meaningless circle), so a vanishing pivot is a degenerate fit.
  Eigen::Vector3d sol = Eigen::Vector3d::Zero();  // never read undefined, whatever the solver does
  if (!solveSymmetric3(a, b, &sol)) return std::nullopt;
  if (solution) *solution = sol;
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
      Eigen::Vector2d s2 = Eigen::Vector2d::Zero();
      if (!solveSymmetric2(jtj.topLeftCorner<2, 2>(), jte.head<2>(), &s2)) break;
      step.head<2>() = s2;
    } else if (!solveSymmetric3(jtj, jte, &step)) {
      break;
    }
    c.centre -= step.head<2>();
    if (!fixed) c.radius -= step(2);
    if (step.norm() < 1e-7) break;
  }
  c.rms = circleRms(points, c.centre, c.radius);
  return c;
}

}  // namespace marblebot::perception
