// The tests that look past a lidar marble window, with values: the context a window gets, the
// χ² quantile they are weighed against, and the aligned corner with faces on exact and on
// scaled points.
#include "perception/corner_context.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "perception/corner_fit.h"

namespace marblebot::perception {
namespace {

TEST(CornerContext, AWindowGetsUpToItsPointsOnEachSide) {
  // A window [5, 10) of a 20-point segment, 4 points each side: [1, 14).
  auto c = withContext(20, 5, 10, 4);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->begin, 1u);
  EXPECT_EQ(c->end, 14u);
  // Cut by the segment's ends, but 4 in all beyond it: still enough.
  c = withContext(12, 2, 10, 4);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->begin, 0u);
  EXPECT_EQ(c->end, 12u);
  c = withContext(10, 4, 10, 4);  // a window starting exactly 4 points in
  ASSERT_TRUE(c);
  EXPECT_EQ(c->begin, 0u);
  EXPECT_EQ(c->end, 10u);
}

TEST(CornerContext, FewerContextPointsThanAskedIsTooLittleToTell) {
  EXPECT_FALSE(withContext(12, 1, 10, 4));  // 3 beyond it in all
  EXPECT_FALSE(withContext(5, 0, 5, 1));    // the whole segment
  EXPECT_TRUE(withContext(13, 1, 10, 4));   // 4
}

// Against the χ² tables: the median of χ²₃ is 2.366, of χ²₁₀ 9.342; the 97.5 % point of
// χ²₁₀ (z = 1.96) is 20.483, of χ²₄ 11.143.
TEST(CornerContext, TheQuantileIsWilsonHilfertys) {
  EXPECT_NEAR(chiSquareQuantile(3.0, 0.0), 2.366, 0.02);
  EXPECT_NEAR(chiSquareQuantile(10.0, 0.0), 9.342, 0.01);
  EXPECT_NEAR(chiSquareQuantile(10.0, 1.96), 20.483, 0.05);
  EXPECT_NEAR(chiSquareQuantile(4.0, 1.96), 11.143, 0.1);
}

// Ten points near a right-angled corner along the axes, the window the middle four.
std::vector<Vec2> nearCorner() {
  std::vector<Vec2> points;
  const double wobble[10] = {0.01, -0.02, 0.015, 0.0, -0.01, 0.02, -0.015, 0.01, 0.0, -0.02};
  for (int i = 0; i < 5; ++i) points.emplace_back(1.0 - 0.2 * i, wobble[i]);      // along x
  for (int i = 0; i < 5; ++i) points.emplace_back(wobble[5 + i], 0.2 * (i + 1));  // along y
  return points;
}

LidarMarbleConfig alignedOnly() {
  LidarMarbleConfig config;
  config.building_axis = Vec2(1.0, 0.0);
  config.aligned_faces_context = 4;
  config.aligned_faces_z = 2.0;
  return config;
}

// The aligned corner's sum of squares over the window and its context is weighed against
// the χ² quantile of n − 2 degrees of freedom: with σ set so that it is 20 σ², ten points
// (8 degrees, quantile 17.8 at z = 2) are no corner; at 16 σ² they are.
TEST(CornerContext, TheAlignedCornerWithFacesWeighsTwoParameters) {
  const std::vector<Vec2> points = nearCorner();
  const double sse = alignedCornerSse(points, Vec2(1.0, 0.0));
  ASSERT_GT(sse, 1e-4);
  LidarMarbleConfig config = alignedOnly();
  ASSERT_GT(chiSquareQuantile(8.0, 2.0), 16.0);
  ASSERT_LT(chiSquareQuantile(8.0, 2.0), 20.0);
  config.noise_sigma = std::sqrt(sse / 20.0);
  EXPECT_FALSE(alignedCornerWithFaces(points, 3, 7, config));
  config.noise_sigma = std::sqrt(sse / 16.0);
  EXPECT_TRUE(alignedCornerWithFaces(points, 3, 7, config));
  // Without the axes, or with no context asked, the test does not judge.
  config.building_axis.reset();
  EXPECT_FALSE(alignedCornerWithFaces(points, 3, 7, config));
  config = alignedOnly();
  config.noise_sigma = std::sqrt(sse / 16.0);
  config.aligned_faces_context = 0;
  EXPECT_FALSE(alignedCornerWithFaces(points, 3, 7, config));
  // Too little context: the window [1, 9) has 2 points beyond it.
  config.aligned_faces_context = 4;
  EXPECT_FALSE(alignedCornerWithFaces(points, 1, 9, config));
}

// The free two-line corner with faces, on the same points: n − 4 degrees of freedom, and the
// looser quantile when the context lies on both sides.
TEST(CornerContext, TheFreeCornerWithFacesWeighsFourParameters) {
  const std::vector<Vec2> points = nearCorner();
  const double sse = twoLineSse(points);
  ASSERT_GT(sse, 1e-5);
  LidarMarbleConfig config;
  config.faces_context = 4;
  config.faces_z = 0.0;
  config.faces_z_both_sides = 2.0;
  // Context on both sides of [3, 7): the z = 2 quantile of 6 degrees (14.7).
  config.noise_sigma = std::sqrt(sse / 15.0);
  EXPECT_FALSE(cornerWithFaces(points, 3, 7, config));
  config.noise_sigma = std::sqrt(sse / 14.0);
  EXPECT_TRUE(cornerWithFaces(points, 3, 7, config));
  // Context on one side only ([0, 6) of 10, 4 beyond its end): the median of 6 degrees (5.35).
  const double one_side = twoLineSse(points);
  config.noise_sigma = std::sqrt(one_side / 5.6);
  EXPECT_FALSE(cornerWithFaces(points, 0, 6, config));
  config.noise_sigma = std::sqrt(one_side / 5.1);
  EXPECT_TRUE(cornerWithFaces(points, 0, 6, config));
  // ... and before its start only ([4, 10), the segment's last points): one side too.
  config.noise_sigma = std::sqrt(one_side / 10.0);
  EXPECT_FALSE(cornerWithFaces(points, 4, 10, config));
}

}  // namespace
}  // namespace marblebot::perception
