// The perception evaluation's scoring rules (tools/eval/perception_scoring.h).
#include "tools/eval/perception_scoring.h"

#include <gtest/gtest.h>

#include <cmath>

namespace marblebot::perception::eval {
namespace {

TEST(PerceptionScoring, MatchingIsOneToOne) {
  // Two detections of one marble: the nearer matches, the second is a false positive.
  const Matching m = matchOneToOne({Vec2(0, 0)}, {Vec2(0.2, 0), Vec2(0.1, 0)}, {0.3});
  EXPECT_EQ(m.truth_to_detection[0], 1);
  EXPECT_EQ(m.detection_to_truth[0], -1);
  EXPECT_EQ(m.detection_to_truth[1], 0);
  EXPECT_EQ(m.matched(), 1);
}

TEST(PerceptionScoring, OneDetectionBetweenTwoMarblesMatchesOnlyOne) {
  const Matching m = matchOneToOne({Vec2(0, 0), Vec2(0.5, 0)}, {Vec2(0.2, 0)}, {0.3, 0.35});
  EXPECT_EQ(m.matched(), 1);
  EXPECT_EQ(m.truth_to_detection[0], 0);  // 0.2 m beats 0.3 m
  EXPECT_EQ(m.truth_to_detection[1], -1);
}

TEST(PerceptionScoring, GateIsPerTruthAndStrict) {
  const Matching m =
      matchOneToOne({Vec2(0, 0), Vec2(5, 0)}, {Vec2(0.3, 0), Vec2(5.29, 0)}, {0.3, 0.3});
  EXPECT_EQ(m.truth_to_detection[0], -1);  // exactly at the gate: outside
  EXPECT_EQ(m.truth_to_detection[1], 1);
}

TEST(PerceptionScoring, NoTruthsOrNoDetections) {
  EXPECT_EQ(matchOneToOne({}, {Vec2(1, 1)}, {}).detection_to_truth[0], -1);
  EXPECT_EQ(matchOneToOne({Vec2(1, 1)}, {}, {1.0}).truth_to_detection[0], -1);
}

TEST(PerceptionScoring, VisibilityComesFromTheSensorAlone) {
  EXPECT_EQ(lidarVisibility(0, 2.0), Visibility::kUnseen);
  EXPECT_EQ(lidarVisibility(1, 2.0), Visibility::kGlimpse);
  EXPECT_EQ(lidarVisibility(kLidarVisibleBeams - 1, 2.0), Visibility::kGlimpse);
  EXPECT_EQ(lidarVisibility(kLidarVisibleBeams, 2.0), Visibility::kVisible);
  EXPECT_EQ(lidarVisibility(40, kLidarMaxRange + 0.01), Visibility::kUnseen);
  EXPECT_EQ(cameraVisibility(kCameraVisiblePixels - 1, 3.0), Visibility::kGlimpse);
  EXPECT_EQ(cameraVisibility(kCameraVisiblePixels, 3.0), Visibility::kVisible);
  EXPECT_EQ(cameraVisibility(500, kCameraMaxDistance + 0.01), Visibility::kUnseen);
  EXPECT_EQ(cameraVisibility(0, 3.0), Visibility::kUnseen);
}

TEST(PerceptionScoring, CameraGateIsRadiusPlusClaimedRangeError) {
  EXPECT_DOUBLE_EQ(cameraGate(0.5, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(cameraGate(0.5, 10.0), 0.5 + kCameraClaimedRangeError * 10.0);
  EXPECT_LT(kLidarGate, 0.5);  // below the marble radius
}

TEST(PerceptionScoring, CornerDistance) {
  const std::vector<Vec2> corners{Vec2(0, 0), Vec2(3, 4)};
  EXPECT_DOUBLE_EQ(nearestCornerDistance(Vec2(3, 3), corners), 1.0);
  EXPECT_DOUBLE_EQ(nearestCornerDistance(Vec2(0.6, 0.8), corners), 1.0);
  EXPECT_TRUE(std::isinf(nearestCornerDistance(Vec2(0, 0), {})));
}

// A wall along x = 2 (robot frame), hit at y = 0 .. (n − 1) × step.
WallView wallAtX2(int n, double step) {
  Line wall;
  wall.r = 2.0;
  wall.alpha = 0.0;
  std::vector<Vec2> hits;
  for (int i = 0; i < n; ++i) hits.emplace_back(2.0, i * step);
  return wallView(wall, hits);
}

Line lineAt(double r, double alpha) {
  Line l;
  l.r = r;
  l.alpha = alpha;
  return l;
}

TEST(PerceptionScoring, WallViewSpanAndVisibility) {
  const WallView v = wallAtX2(6, 0.1);
  EXPECT_EQ(v.beams, 6);
  EXPECT_NEAR(v.span, 0.5, 1e-12);
  EXPECT_TRUE(wallVisible(v));
  EXPECT_FALSE(wallLong(v));
  EXPECT_FALSE(wallVisible(wallAtX2(5, 0.2)));    // too few beams
  EXPECT_FALSE(wallVisible(wallAtX2(10, 0.05)));  // too short
  EXPECT_TRUE(wallLong(wallAtX2(11, 0.1)));
}

TEST(PerceptionScoring, LineTruePositivesAndFalsePositives) {
  const std::vector<WallView> walls{wallAtX2(20, 0.1), wallAtX2(3, 0.1)};
  // One line on the wall (within 5 cm and 2°), one 10 cm off, one at 3°.
  const std::vector<Line> lines{lineAt(2.04, 0.01), lineAt(2.10, 0.0),
                                lineAt(2.0, 3.0 * M_PI / 180)};
  const LineCounts c = scoreLines(lines, walls);
  EXPECT_EQ(c.detections, 3);
  EXPECT_EQ(c.false_lines, 2);
  EXPECT_EQ(c.visible, 1);  // the 3-beam wall is not visible
  EXPECT_EQ(c.found, 1);
  EXPECT_EQ(c.long_visible, 1);
  EXPECT_EQ(c.long_found, 1);
}

TEST(PerceptionScoring, ALineOnAnUnseenWallIsNoFalsePositive) {
  // A wall seen by too few beams to count as visible still makes its line correct.
  const LineCounts c = scoreLines({lineAt(2.0, 0.0)}, {wallAtX2(3, 0.1)});
  EXPECT_EQ(c.false_lines, 0);
  EXPECT_EQ(c.visible, 0);
}

TEST(PerceptionScoring, TwoLinesOnOneWallFindItOnce) {
  const LineCounts c = scoreLines({lineAt(2.0, 0.0), lineAt(2.01, 0.0)}, {wallAtX2(20, 0.1)});
  EXPECT_EQ(c.found, 1);
  EXPECT_EQ(c.false_lines, 0);
}

// The bound's fit: exact without noise; with noise, the angle spreads as a least-squares
// fit's does, σ / sqrt(Σ (y − ȳ)²) for a wall seen head on.
TEST(PerceptionScoring, TheIdealWallFitSpreadsAsTheNoiseSays) {
  std::vector<Vec2> hits;
  for (int i = 0; i < 11; ++i) hits.emplace_back(2.0, -0.5 + 0.1 * i);
  std::mt19937_64 rng(3);
  const Line exact = idealWallFit(hits, Vec2(0.0, 0.0), 0.0, rng);
  EXPECT_NEAR(exact.r, 2.0, 1e-12);
  EXPECT_NEAR(std::remainder(exact.alpha, 2 * M_PI), 0.0, 1e-12);
  const double spread_y = std::sqrt(11 * 0.1 * 0.1 * (11 * 11 - 1) / 12.0);  // sqrt(Σ (y − ȳ)²)
  for (const double sigma : {0.01, 0.03}) {
    double sum2 = 0.0, r_sum2 = 0.0;
    const int n = 4000;
    for (int k = 0; k < n; ++k) {
      const Line l = idealWallFit(hits, Vec2(0.0, 0.0), sigma, rng);
      const double a = std::remainder(l.alpha, 2 * M_PI);
      sum2 += a * a;
      r_sum2 += (l.r - 2.0) * (l.r - 2.0);
    }
    const double expected = sigma / spread_y;
    EXPECT_NEAR(std::sqrt(sum2 / n), expected, 0.1 * expected) << "σ = " << sigma;
    EXPECT_NEAR(std::sqrt(r_sum2 / n), sigma / std::sqrt(11.0), 0.15 * sigma / std::sqrt(11.0));
  }
}

TEST(PerceptionScoring, RatioOfNothingIsNaN) {
  EXPECT_TRUE(std::isnan(ratio(0, 0)));
  EXPECT_DOUBLE_EQ(ratio(1, 4), 0.25);
}

}  // namespace
}  // namespace marblebot::perception::eval
