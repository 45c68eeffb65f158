// The corner models of the lidar marble tests on exact corners: a right-angled corner is
// fitted exactly by both models at any orientation, a 120° corner only by the free one.
#include "perception/corner_fit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace marblebot::perception {
namespace {

// Five points on each of two faces meeting at the origin: the first along `first`
// (towards the corner), the second along `second` (away from it).
std::vector<Vec2> corner(double first, double second) {
  std::vector<Vec2> points;
  for (int i = 0; i < 5; ++i) {
    const double t = 1.0 - 0.225 * i;
    points.emplace_back(t * std::cos(first), t * std::sin(first));
  }
  for (int i = 4; i >= 0; --i) {
    const double t = 1.0 - 0.225 * i;
    points.emplace_back(t * std::cos(second), t * std::sin(second));
  }
  return points;
}

TEST(CornerFit, ARightAngledCornerFitsBothModelsExactlyAtAnyOrientation) {
  for (double theta : {0.0, 0.3, 0.7, 2.0, -1.2}) {
    const std::vector<Vec2> points = corner(theta + M_PI / 2, theta);
    EXPECT_NEAR(rightCornerSse(points), 0.0, 1e-12) << theta;
    EXPECT_NEAR(twoLineSse(points), 0.0, 1e-12) << theta;
  }
}

TEST(CornerFit, A120DegreeCornerFitsOnlyTheFreeModel) {
  for (double theta : {0.0, 0.7}) {
    const std::vector<Vec2> points = corner(theta + 2.0 * M_PI / 3, theta);
    EXPECT_NEAR(twoLineSse(points), 0.0, 1e-12) << theta;
    EXPECT_GT(rightCornerSse(points), 0.01) << theta;
  }
}

TEST(CornerFit, AStraightLineIsNoRightAngledCorner) {
  std::vector<Vec2> points;
  for (int i = 0; i < 10; ++i) points.emplace_back(0.1 * i, 0.05 * i);
  EXPECT_NEAR(twoLineSse(points), 0.0, 1e-12);  // a straight line is a corner of 180°
  EXPECT_GT(rightCornerSse(points), 0.003);
}

TEST(CornerFit, TooFewPointsToTell) {
  const std::vector<Vec2> four{{0, 0}, {1, 0}, {1, 1}, {0, 2}};
  EXPECT_EQ(twoLineSse(four), 0.0);
  EXPECT_EQ(rightCornerSse(std::span<const Vec2>(four).first(3)), 0.0);
}

// Five points are the fewest two lines do not fit exactly: five on an arc leave a residual.
TEST(CornerFit, FivePointsOnAnArcAreNoTwoLines) {
  std::vector<Vec2> five;
  for (int i = 0; i < 5; ++i) five.emplace_back(std::cos(0.3 * i), std::sin(0.3 * i));
  EXPECT_GT(twoLineSse(five), 1e-6);
}

// The corner along the building's axes: exact on a right-angled corner whose faces lie along
// the axes, whichever axis the first face follows; not on the same corner turned off them.
TEST(CornerFit, ACornerAlongTheAxesFitsTheAlignedModelExactly) {
  const Vec2 axis(std::cos(0.4), std::sin(0.4));
  for (double theta : {0.4, 0.4 + M_PI / 2, 0.4 + M_PI, 0.4 - M_PI / 2}) {
    const std::vector<Vec2> points = corner(theta + M_PI / 2, theta);
    EXPECT_NEAR(alignedCornerSse(points, axis), 0.0, 1e-12) << theta;
  }
  // Turned by 0.1 rad off the axes: each face's points spread across its fixed direction.
  EXPECT_GT(alignedCornerSse(corner(0.5 + M_PI / 2, 0.5), axis), 1e-3);
}

// A straight face along an axis is a corner with all its points on one face; a face off the
// axes is none.
TEST(CornerFit, AStraightFaceAlongAnAxisFitsTheAlignedModelExactly) {
  std::vector<Vec2> along, off;
  for (int i = 0; i < 6; ++i) {
    along.emplace_back(2.0 + 0.1 * i, 1.0);  // along x, the axis's quarter turn is y
    off.emplace_back(2.0 + 0.1 * i, 1.0 + 0.05 * i);
  }
  EXPECT_NEAR(alignedCornerSse(along, Vec2(0.0, 1.0)), 0.0, 1e-12);
  EXPECT_GT(alignedCornerSse(off, Vec2(0.0, 1.0)), 1e-3);
}

// The split is searched over every point: a corner whose apex lies next to a window's end
// (one point on the second face) is exact too, and five points of an arc are no corner.
TEST(CornerFit, TheAlignedSplitReachesTheWindowsEnds) {
  std::vector<Vec2> hook;
  for (int i = 0; i < 5; ++i) hook.emplace_back(0.2 * i, 0.0);
  hook.emplace_back(0.8, 0.3);
  EXPECT_NEAR(alignedCornerSse(hook, Vec2(1.0, 0.0)), 0.0, 1e-12);
  std::reverse(hook.begin(), hook.end());
  EXPECT_NEAR(alignedCornerSse(hook, Vec2(1.0, 0.0)), 0.0, 1e-12);
  std::vector<Vec2> arc;
  for (int i = 0; i < 5; ++i) arc.emplace_back(std::cos(0.3 * i), std::sin(0.3 * i));
  EXPECT_GT(alignedCornerSse(arc, Vec2(1.0, 0.0)), 1e-3);
}

// Two points make a face of known direction no better than any other number: off the axes
// they leave a residual (only one point on a face is free).
TEST(CornerFit, TwoPointsOffTheAxesAreNoAlignedFace) {
  std::vector<Vec2> points;
  for (int i = 0; i < 4; ++i) points.emplace_back(0.2 * i, 0.0);
  points.emplace_back(0.7, 0.2);
  points.emplace_back(0.9, 0.4);  // the last two on a 45° line, along neither axis
  EXPECT_GT(alignedCornerSse(points, Vec2(1.0, 0.0)), 0.005);
}

// The sums are taken about the first point, so that a corner far from the frame's origin
// fits as exactly as one beside it (sums of squares about the origin would cancel there).
TEST(CornerFit, TheAlignedCornerFitsAsExactlyFarFromTheOrigin) {
  const Vec2 axis(std::cos(0.4), std::sin(0.4));
  std::vector<Vec2> near = corner(0.4 + M_PI / 2, 0.4);
  for (std::size_t i = 0; i < near.size(); ++i)
    near[i] += 0.01 * Vec2(std::sin(3.0 * i), std::cos(5.0 * i));
  std::vector<Vec2> far = near;
  for (Vec2& p : far) p += Vec2(3e4, -2e4);
  const double sse = alignedCornerSse(near, axis);
  ASSERT_GT(sse, 1e-4);
  EXPECT_NEAR(alignedCornerSse(far, axis), sse, 1e-9);
}

}  // namespace
}  // namespace marblebot::perception
