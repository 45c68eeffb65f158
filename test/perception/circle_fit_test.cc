// Circle fits (perception/circle_fit.cc) on arcs with known centre and radius: the
// algebraic Kåsa fit, its normal-equation solver, the geometric refinement with a free
// and a fixed radius, and the RMS residual.
#include "perception/circle_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace marblebot::perception {
namespace {

// `n` points on an arc of the circle (centre, radius) from angle a0 to a1, each pushed
// radially by `bump` alternately out and in (a deterministic, zero-mean residual).
std::vector<Vec2> arc(const Vec2& centre, double radius, double a0, double a1, int n,
                      double bump = 0.0) {
  std::vector<Vec2> points;
  for (int i = 0; i < n; ++i) {
    const double a = a0 + (a1 - a0) * i / (n - 1);
    const double r = radius + (i % 2 == 0 ? bump : -bump);
    points.push_back(centre + r * Vec2(std::cos(a), std::sin(a)));
  }
  return points;
}

TEST(CircleFit, KasaRecoversAnExactCircleFarFromTheOrigin) {
  const Vec2 centre(12.5, -7.25);
  const auto points = arc(centre, 0.49, -0.8, 0.9, 15);
  const auto c = fitCircleKasa(points);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->centre.x(), 12.5, 1e-9);
  EXPECT_NEAR(c->centre.y(), -7.25, 1e-9);
  EXPECT_NEAR(c->radius, 0.49, 1e-9);
  EXPECT_NEAR(c->rms, 0.0, 1e-9);
}

TEST(CircleFit, KasaRmsIsTheGeometricResidual) {
  // A full circle with residuals ±1 cm: centre and radius stay, rms is 1 cm.
  const auto points = arc(Vec2(1.0, 2.0), 2.0, 0.0, 2 * std::numbers::pi * 39 / 40, 40, 0.01);
  const auto c = fitCircleKasa(points);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->centre.x(), 1.0, 2e-3);
  EXPECT_NEAR(c->centre.y(), 2.0, 2e-3);
  EXPECT_NEAR(c->radius, 2.0, 1e-3);
  EXPECT_NEAR(c->rms, 0.01, 1e-3);
}

TEST(CircleFit, KasaRejectsTooFewAndCollinearPoints) {
  const std::vector<Vec2> two{{0, 0}, {1, 1}};
  EXPECT_FALSE(fitCircleKasa(two).has_value());
  EXPECT_FALSE(fitCircleKasa(std::vector<Vec2>{}).has_value());
  const std::vector<Vec2> line{{0, 0}, {1, 1}, {2, 2}, {3, 3}};
  EXPECT_FALSE(fitCircleKasa(line).has_value());
  // Lines along either axis, and all points in one place: each pivot of the normal
  // equations can be the one that vanishes.
  for (const std::vector<Vec2>& degenerate :
       {std::vector<Vec2>{{2, -1}, {2, 0}, {2, 1}, {2, 3}},
        std::vector<Vec2>{{-1, 5}, {0, 5}, {4, 5}}, std::vector<Vec2>{{1, 1}, {1, 1}, {1, 1}}}) {
    EXPECT_FALSE(fitCircleKasa(degenerate).has_value()) << degenerate.front().transpose();
  }
  EXPECT_FALSE(
      solveKasaNormalEquations(Eigen::Matrix3d::Zero(), Eigen::Vector3d::Zero(), Vec2::Zero())
          .has_value());
  const std::vector<Vec2> three{{1, 0}, {0, 1}, {-1, 0}};
  const auto c = fitCircleKasa(three);
  ASSERT_TRUE(c.has_value()) << "three points make a circle";
  EXPECT_NEAR(c->radius, 1.0, 1e-12);
  EXPECT_NEAR(c->centre.norm(), 0.0, 1e-12);
}

TEST(CircleFit, NormalEquationsWithAnOrigin) {
  // The unit circle about (3, 4) in coordinates relative to (3, 4): x² + y² − 1 = 0, so
  // D = E = 0 and F = −1. Normal equations of the points (1,0), (0,1), (−1,0), (0,−1).
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const Vec2& d : {Vec2(1, 0), Vec2(0, 1), Vec2(-1, 0), Vec2(0, -1)}) {
    const Eigen::Vector3d row(d.x(), d.y(), 1.0);
    a += row * row.transpose();
    b -= row * d.squaredNorm();
  }
  const auto c = solveKasaNormalEquations(a, b, Vec2(3, 4));
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->centre.x(), 3.0, 1e-12);
  EXPECT_NEAR(c->centre.y(), 4.0, 1e-12);
  EXPECT_NEAR(c->radius, 1.0, 1e-12);
  EXPECT_EQ(c->rms, 0.0) << "left to the caller";

  // A solution with r² = 0 (D = E = F = 0) or r² < 0 is no circle.
  EXPECT_FALSE(
      solveKasaNormalEquations(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), Vec2::Zero())
          .has_value());
  EXPECT_FALSE(
      solveKasaNormalEquations(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 1), Vec2::Zero())
          .has_value());
  // A singular system gives non-finite values: no circle either.
  EXPECT_FALSE(
      solveKasaNormalEquations(Eigen::Matrix3d::Zero(), Eigen::Vector3d(1, 1, 1), Vec2::Zero())
          .has_value());
}

TEST(CircleFit, RmsOfPointsAgainstACircle) {
  const std::vector<Vec2> points{{2, 0}, {0, 3}};  // residuals +1 and +2 against r = 1
  EXPECT_NEAR(circleRms(points, Vec2::Zero(), 1.0), std::sqrt((1.0 + 4.0) / 2.0), 1e-12);
  const std::vector<Vec2> inside{{0.5, 0}};  // residual −0.5
  EXPECT_NEAR(circleRms(inside, Vec2::Zero(), 1.0), 0.5, 1e-12);
  EXPECT_EQ(circleRms(std::vector<Vec2>{}, Vec2::Zero(), 1.0), 0.0);
}

TEST(CircleFit, RefineFreeRadiusConvergesFromAnOffStart) {
  const Vec2 centre(4.0, 1.0);
  const auto points = arc(centre, 0.49, 2.2, 4.0, 20);  // the side facing the lidar
  Circle start;
  start.centre = centre + Vec2(0.1, -0.08);
  start.radius = 0.4;
  const Circle c = refineCircle(points, start);
  EXPECT_NEAR(c.centre.x(), 4.0, 1e-6);
  EXPECT_NEAR(c.centre.y(), 1.0, 1e-6);
  EXPECT_NEAR(c.radius, 0.49, 1e-6);
  EXPECT_NEAR(c.rms, 0.0, 1e-6);
}

TEST(CircleFit, RefineFixedRadiusHoldsItAndFindsTheCentre) {
  // Points on a circle of radius 0.5; fitted with the radius held at 0.5 from a start
  // with the wrong radius, the centre converges and the radius stays.
  const Vec2 centre(-2.0, 3.0);
  const auto points = arc(centre, 0.5, -0.6, 0.6, 25);
  Circle start;
  start.centre = centre + Vec2(0.05, 0.04);
  start.radius = 0.3;
  const Circle c = refineCircle(points, start, 0.5);
  EXPECT_EQ(c.radius, 0.5);
  EXPECT_NEAR(c.centre.x(), -2.0, 1e-6);
  EXPECT_NEAR(c.centre.y(), 3.0, 1e-6);
  EXPECT_NEAR(c.rms, 0.0, 1e-6);

  // Held at a radius the points do not have, the residual shows it.
  const Circle wrong = refineCircle(points, start, 0.6);
  EXPECT_EQ(wrong.radius, 0.6);
  EXPECT_GT(wrong.rms, 1e-3);
  EXPECT_LT(wrong.rms, 0.1);
}

TEST(CircleFit, RefineWithNoIterationsOnlyScoresTheStart) {
  const auto points = arc(Vec2::Zero(), 1.0, 0.0, 1.0, 10);
  Circle start;
  start.centre = Vec2(0.1, 0.0);
  start.radius = 1.0;
  const Circle c = refineCircle(points, start, 0.0, 0);
  EXPECT_EQ(c.centre, start.centre);
  EXPECT_EQ(c.radius, 1.0);
  EXPECT_NEAR(c.rms, circleRms(points, start.centre, 1.0), 1e-15);
  EXPECT_GT(c.rms, 0.01);
}

}  // namespace
}  // namespace marblebot::perception
