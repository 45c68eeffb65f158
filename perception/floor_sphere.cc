#include "perception/floor_sphere.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace marblebot::perception {
using Eigen::Vector3d;

double floorSphereHalfAngle(const FloorSphere& sphere, const Vector3d& centre, double offset) {
  return std::asin(std::min(1.0, sphere.radius / centre.norm())) - offset;
}

namespace {

// The sum of squared residuals, and (when jtj is given) the normal equations of its
// Gauss–Newton step in (x, y). A ray's residual is its angle θ to the axis less the outline's
// half-angle φ, to first order and without an acos: (cos φ − cos θ) / sin φ (the rays that
// count lie within a pixel or two of the outline). Infinite where the model does not hold.
double floorSphereCost(const FloorSphere& sphere, std::span<const Vector3d> rays,
                       std::span<const std::uint32_t> use, double offset, const Vector3d& c,
                       Eigen::Matrix2d* jtj = nullptr, Eigen::Vector2d* jtr = nullptr) {
  const double r = sphere.radius, n = c.norm();
  if (!(n > r) || !(c.x() > 0.0)) return std::numeric_limits<double>::infinity();
  const Vector3d axis = c / n;
  const double sin_true = r / n, cos_true = std::sqrt(1.0 - sin_true * sin_true);
  const double phi = std::asin(sin_true) - offset;
  const double sin_phi = std::sin(phi), cos_phi = std::cos(phi);
  if (!(sin_phi > 0.0)) return std::numeric_limits<double>::infinity();
  // ∂φ/∂C = −R·axis / (n² cos φ_true); ∂(d·axis)/∂C = (d − (d·axis)·axis) / n.
  const Vector3d dphi = -(r / (n * n * cos_true)) * axis;
  if (jtj != nullptr) jtj->setZero(), jtr->setZero();
  double cost = 0.0;
  for (std::uint32_t i : use) {
    const Vector3d& d = rays[i];
    const double along = d.dot(axis);
    const double residual = (cos_phi - along) / sin_phi;
    cost += residual * residual;
    if (jtj == nullptr) continue;
    // r = cot φ − along / sin φ: ∂r/∂φ = −(1 − along·cos φ) / sin² φ.
    const Vector3d g = -((1.0 - along * cos_phi) / (sin_phi * sin_phi)) * dphi -
                       (d - along * axis) / (n * sin_phi);
    const Eigen::Vector2d j(g.x(), g.y());
    *jtj += j * j.transpose();
    *jtr += j * residual;
  }
  return cost;
}

}  // namespace

bool refineFloorSphere(const FloorSphere& sphere, std::span<const Vector3d> rays,
                       std::span<const std::uint32_t> use, double offset, Vector3d* centre,
                       int iterations) {
  Vector3d c(centre->x(), centre->y(), sphere.rise);
  Eigen::Matrix2d jtj;
  Eigen::Vector2d jtr;
  double cost = floorSphereCost(sphere, rays, use, offset, c, &jtj, &jtr);
  if (!std::isfinite(cost)) return false;
  for (int it = 0; it < iterations; ++it) {
    if (!(jtj.determinant() > 1e-12 * jtj.trace() * jtj.trace())) return false;
    Eigen::Vector2d step = -jtj.ldlt().solve(jtr);
    if (!step.allFinite()) return false;
    // The residuals are far from linear in the range (β ≈ R / range): a full step from a
    // start well off can overshoot, so it is halved until the cost falls. The trials form no
    // normal equations: the taken point's are formed once more below, which is cheaper
    // (forming them in every trial measured 170 → 183 µs a frame: halvings are common).
    Vector3d next = c;
    double next_cost = cost;
    for (int halving = 0; halving < 12; ++halving, step *= 0.5) {
      next = Vector3d(c.x() + step.x(), c.y() + step.y(), c.z());
      next_cost = floorSphereCost(sphere, rays, use, offset, next);
      if (next_cost <= cost) break;
    }
    if (!(next_cost <= cost)) break;  // no step lowers the cost: c is the minimum, to rounding
    const bool settled = step.norm() < 1e-9 * c.norm();
    c = next;
    cost = floorSphereCost(sphere, rays, use, offset, c, &jtj, &jtr);
    if (settled) break;
  }
  *centre = c;
  return true;
}

}  // namespace marblebot::perception
