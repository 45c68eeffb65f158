#include "perception/line_fit.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace marblebot::perception {
namespace {

std::vector<Vec2> pointsOnLine(double r, double alpha, double from, double to, int n,
                               double sigma = 0.0, unsigned seed = 3) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma > 0 ? sigma : 1.0);
  const Vec2 normal(std::cos(alpha), std::sin(alpha)), along(-normal.y(), normal.x());
  std::vector<Vec2> out;
  for (int i = 0; i < n; ++i) {
    const double s = from + (to - from) * i / (n - 1);
    out.push_back(r * normal + s * along + (sigma > 0 ? noise(rng) : 0.0) * normal);
  }
  return out;
}

class LineFitAtAngle : public ::testing::TestWithParam<double> {};

TEST_P(LineFitAtAngle, RecoversNormalFormExactly) {
  const double alpha = GetParam();
  const Line line = fitLine(pointsOnLine(2.5, alpha, -1.0, 3.0, 30));
  EXPECT_NEAR(line.r, 2.5, 1e-9);
  EXPECT_NEAR(std::abs(angleDiff(line.alpha, wrapAngle(alpha))), 0.0, 1e-9);
  EXPECT_NEAR(line.rms, 0.0, 1e-6);  // sqrt of a cancelling difference
  EXPECT_EQ(line.npoints, 30);
  EXPECT_NEAR(line.length(), 4.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(AllQuadrants, LineFitAtAngle,
                         ::testing::Values(0.0, 0.3, 1.2, std::numbers::pi / 2, 2.0, 3.0, -0.4,
                                           -1.5, -2.9, std::numbers::pi));

TEST(LineFit, NormalisesToPositiveR) {
  // Points on x = -2: the normal points to -x, r = 2.
  const Line line = fitLine(pointsOnLine(2.0, std::numbers::pi, -1, 1, 10));
  EXPECT_NEAR(line.r, 2.0, 1e-9);
  EXPECT_NEAR(std::abs(line.alpha), std::numbers::pi, 1e-9);
}

TEST(LineFit, MatchesTheScatterMatrixEigenvector) {
  // The TLS normal is the eigenvector of the smallest eigenvalue of the scatter matrix.
  const auto pts = pointsOnLine(1.7, 0.8, -2, 2, 50, 0.05);
  const Line line = fitLine(pts);
  Vec2 mean = Vec2::Zero();
  for (const auto& p : pts) mean += p;
  mean /= pts.size();
  Eigen::Matrix2d s = Eigen::Matrix2d::Zero();
  for (const auto& p : pts) s += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(s);
  const Vec2 n = eig.eigenvectors().col(0);
  EXPECT_NEAR(std::abs(n.dot(line.normal())), 1.0, 1e-9);
  EXPECT_NEAR(line.rms, std::sqrt(eig.eigenvalues()(0) / pts.size()), 1e-9);
}

TEST(LineFit, TheSeedsPrintedFormulaIsWrong) {
  // Eq. 3.10 as printed, Σ[(x−x̄) − (y−ȳ)] in the numerator, is zero for any centred set:
  // it always gives α = 0 or ±π/2. A line at α = 0.8 shows the difference.
  const auto pts = pointsOnLine(1.0, 0.8, -2, 2, 20);
  Vec2 mean = Vec2::Zero();
  for (const auto& p : pts) mean += p;
  mean /= pts.size();
  double num = 0, den = 0;
  for (const auto& p : pts) {
    num += (p.x() - mean.x()) - (p.y() - mean.y());
    den += std::pow(p.x() - mean.x(), 2) - std::pow(p.y() - mean.y(), 2);
  }
  const double seed_alpha = 0.5 * std::atan2(-2 * num, den);
  EXPECT_GT(std::abs(angleDiff(seed_alpha, 0.8)), 0.5);
  EXPECT_NEAR(fitLine(pts).alpha, 0.8, 1e-9);
}

TEST(LineFit, AccumulatorAddRemoveAgreesWithBatch) {
  const auto pts = pointsOnLine(3.0, -1.0, 0, 2, 20, 0.02);
  LineAccumulator acc;
  for (const auto& p : pts) acc.add(p);
  acc.add(Vec2(10, 10));
  acc.remove(Vec2(10, 10));
  const Line a = acc.fit(), b = fitLine(pts);
  EXPECT_NEAR(a.r, b.r, 1e-9);
  EXPECT_NEAR(a.alpha, b.alpha, 1e-9);
  EXPECT_NEAR(a.rms, b.rms, 1e-9);
}

TEST(LineFit, TransformToWorldFrame) {
  // A wall 2 m ahead of a robot at (1, 1) facing north is the world line y = 3.
  Line local = fitLine(pointsOnLine(2.0, 0.0, -1, 1, 10));
  const Line world = transformLine(local, Pose2D{1.0, 1.0, std::numbers::pi / 2});
  EXPECT_NEAR(world.r, 3.0, 1e-9);
  EXPECT_NEAR(world.alpha, std::numbers::pi / 2, 1e-9);
}

// The angle uncertainty needs one residual degree of freedom: none for two points, a
// real value from three on (σ² = Σd² / (n − 2) over the spread along the line).
TEST(LineFit, AlphaSigmaFromThreePointsOn) {
  LineAccumulator acc;
  acc.add(Vec2(0.0, 0.0));
  acc.add(Vec2(1.0, 0.0));
  EXPECT_EQ(acc.alphaSigma(), 0.0);
  acc.add(Vec2(2.0, 0.03));
  const double three = acc.alphaSigma();
  EXPECT_GT(three, 1e-3);
  EXPECT_LT(three, 0.1);
}

}  // namespace
}  // namespace marblebot::perception
