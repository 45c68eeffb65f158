// The outline of a sphere on the floor (perception/floor_sphere.cc), on rays drawn exactly on
// the tangent cone of known centres: the Gauss–Newton refinement returns the centre from a
// start a metre off, honours the contour's offset, and on a short arc with alternating angle
// errors stays far closer than a free cone fitted to the same rays.
#include "perception/floor_sphere.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <vector>

namespace marblebot::perception {
namespace {

using Eigen::Vector3d;

// Rays on the outline of the sphere at `centre`, at angles psi0..psi1 around its axis (0:
// the outline's top), each tilted by ±`bump` rad alternately (a zero-mean error).
std::vector<Vector3d> outline(const FloorSphere& s, const Vector3d& centre, double psi0,
                              double psi1, int n, double bump = 0.0) {
  const Vector3d axis = centre.normalized();
  const Vector3d e1 = (Vector3d::UnitZ() - axis.z() * axis).normalized();
  const Vector3d e2 = axis.cross(e1);
  const double beta = std::asin(s.radius / centre.norm());
  std::vector<Vector3d> rays;
  for (int i = 0; i < n; ++i) {
    const double psi = psi0 + (psi1 - psi0) * i / (n - 1);
    const double b = beta + (i % 2 == 0 ? bump : -bump);
    rays.push_back(std::cos(b) * axis + std::sin(b) * (std::cos(psi) * e1 + std::sin(psi) * e2));
  }
  return rays;
}

std::vector<std::uint32_t> all(std::size_t n) {
  std::vector<std::uint32_t> use(n);
  for (std::uint32_t i = 0; i < n; ++i) use[i] = i;
  return use;
}

TEST(FloorSphere, HalfAngleIsThatOfTheTangentConeLessTheOffset) {
  const FloorSphere s{0.5, 0.15};
  const Vector3d centre(2.0, 0.0, 0.15);
  EXPECT_NEAR(floorSphereHalfAngle(s, centre, 0.01), std::asin(0.5 / centre.norm()) - 0.01, 1e-15);
}

TEST(FloorSphere, RefinementReturnsTheCentreFromAMetreOff) {
  const FloorSphere s{0.5, 0.15};
  const Vector3d centre(5.0, 1.5, 0.15);
  const auto rays = outline(s, centre, -1.0, 1.0, 30);
  Vector3d start(6.0, 1.0, 0.15);
  ASSERT_TRUE(refineFloorSphere(s, rays, all(rays.size()), 0.0, &start, 20));
  EXPECT_LT((start - centre).norm(), 1e-7);
}

TEST(FloorSphere, RefinementHonoursTheOffset) {
  // Rays on a cone narrower by `offset` than the true outline give the true centre when the
  // refinement is told the offset, and a farther one when it is not.
  const FloorSphere s{0.5, 0.15};
  const Vector3d centre(4.0, 0.0, 0.15);
  const double offset = 0.002;
  const double beta = std::asin(0.5 / centre.norm()) - offset;
  const FloorSphere narrower{centre.norm() * std::sin(beta), 0.15};
  const auto rays = outline(narrower, centre, 0.0, 2.0 * std::numbers::pi, 40);
  Vector3d told = centre, untold = centre;
  ASSERT_TRUE(refineFloorSphere(s, rays, all(rays.size()), offset, &told, 20));
  ASSERT_TRUE(refineFloorSphere(s, rays, all(rays.size()), 0.0, &untold, 20));
  EXPECT_LT((told - centre).norm(), 1e-6);
  EXPECT_GT(untold.norm() - centre.norm(), 0.01);
}

TEST(FloorSphere, AShortNoisyArcFixesTheCentreBetterThanAFreeCone) {
  // A sixth of the outline, its side, with ±0.5 px of angle error at fx = 277: the
  // floor-constrained fit stays within 15 cm (2.5 % of the range); a free cone fitted to the
  // same rays (the plane m·d = 1 by least squares) is off by more than a metre.
  const FloorSphere s{0.5, 0.15};
  const Vector3d centre(6.0, -1.0, 0.15);
  const auto rays = outline(s, centre, 1.2, 1.2 + std::numbers::pi / 3.0, 24, 0.5 / 277.0);
  Vector3d fit(7.0, -0.5, 0.15);
  ASSERT_TRUE(refineFloorSphere(s, rays, all(rays.size()), 0.0, &fit, 20));
  EXPECT_LT((fit - centre).norm(), 0.15) << fit.transpose();

  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Vector3d b = Vector3d::Zero();
  for (const Vector3d& d : rays) a += d * d.transpose(), b += d;
  const Vector3d m = a.ldlt().solve(b);
  const Vector3d free_centre = (0.5 / std::sin(std::acos(1.0 / m.norm()))) * m.normalized();
  EXPECT_GT((free_centre - centre).norm(), 1.0) << free_centre.transpose();
}

// The header's cost, written out: the sum over rays of ((cos φ − d·axis) / sin φ)², with φ
// the outline's half-angle at centre c.
double firstOrderCost(const FloorSphere& s, const std::vector<Vector3d>& rays, const Vector3d& c) {
  const double phi = floorSphereHalfAngle(s, c, 0.0);
  double cost = 0.0;
  for (const Vector3d& d : rays) {
    const double r = (std::cos(phi) - d.dot(c.normalized())) / std::sin(phi);
    cost += r * r;
  }
  return cost;
}

// On rays with an error the fit ends where its cost is flat: its derivatives are those of
// its cost. A near marble (1.2 m, half-angle 25°), where the half-angle's own derivative
// weighs most. The slope there is ~1e-10 (rounding); a Jacobian off by the half-angle's
// cosine leaves the fit 1e-5 m off the minimum, where the slope is ~1e-5.
TEST(FloorSphere, RefinementEndsAtTheLeastSquaresMinimum) {
  const FloorSphere s{0.5, 0.15};
  const Vector3d centre(1.2, 0.4, 0.15);
  const auto rays = outline(s, centre, -0.3, 1.9, 20, 0.01);
  Vector3d fit(1.3, 0.3, 0.15);
  ASSERT_TRUE(refineFloorSphere(s, rays, all(rays.size()), 0.0, &fit, 30));
  const double h = 1e-7;
  for (const Vector3d& e : {Vector3d::UnitX().eval(), Vector3d::UnitY().eval()}) {
    const double slope =
        (firstOrderCost(s, rays, fit + h * e) - firstOrderCost(s, rays, fit - h * e)) / (2.0 * h);
    EXPECT_LT(std::abs(slope), 1e-7) << e.transpose();
  }
}

TEST(FloorSphere, RefinementRefusesACentreBehindTheCamera) {
  const FloorSphere s{0.5, 0.15};
  const auto rays = outline(s, Vector3d(3.0, 0.0, 0.15), 0.0, 1.0, 6);
  Vector3d start(-3.0, 0.0, 0.15);
  EXPECT_FALSE(refineFloorSphere(s, rays, all(rays.size()), 0.0, &start));
  EXPECT_EQ(start.x(), -3.0);
}

}  // namespace
}  // namespace marblebot::perception
