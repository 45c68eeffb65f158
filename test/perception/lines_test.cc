// Both line extractors on hand-made sweeps: single walls at known (r, α), room corners,
// a closed room, noise, and the seed's noise-free rule.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include "perception/incremental_lines.h"
#include "perception/split_and_merge.h"
#include "synthetic.h"

namespace marblebot::perception {
namespace {

using testing::makeScan;
using testing::SyntheticWorld;

using Extractor = std::function<std::vector<Line>(const std::vector<Segment>&, const LineConfig&)>;

struct Algorithm {
  std::string name;
  Extractor run;
};

std::ostream& operator<<(std::ostream& os, const Algorithm& a) { return os << a.name; }

class Lines : public ::testing::TestWithParam<Algorithm> {
 protected:
  std::vector<Line> extract(const SyntheticWorld& world, const Pose2D& pose, double sigma,
                            LineConfig config = {}, unsigned seed = 1) {
    const Scan scan = makeScan(world, pose, sigma, seed);
    config.noise_sigma = std::max(sigma, 0.005);
    const auto segments = splitSegments(scanPoints(scan, pose), scan.angle_increment);
    return GetParam().run(segments, config);
  }
};

// True when some line has (r, α) within the evaluation's tolerances (5 cm, 2°).
bool hasLine(const std::vector<Line>& lines, double r, double alpha, double dr = 0.05,
             double da = 2.0 * std::numbers::pi / 180) {
  for (const Line& l : lines) {
    if (std::abs(l.r - r) < dr && std::abs(angleDiff(l.alpha, alpha)) < da) return true;
  }
  return false;
}

// A square room 8 m × 8 m centred on the origin.
SyntheticWorld squareRoom() {
  return {{{{-4, -4}, {4, -4}}, {{4, -4}, {4, 4}}, {{4, 4}, {-4, 4}}, {{-4, 4}, {-4, -4}}}, {}};
}

TEST_P(Lines, SingleWallAtKnownNormalForm) {
  // The wall x cos α + y sin α = r in the robot frame, for several α in front of the robot.
  for (double alpha : {0.0, 0.4, -0.7, 1.2}) {
    const double r = 3.0;
    const Vec2 n(std::cos(alpha), std::sin(alpha)), t(-n.y(), n.x());
    SyntheticWorld world{{{r * n - 6 * t, r * n + 6 * t}}, {}};
    const auto lines = extract(world, Pose2D{}, 0.0);
    ASSERT_GE(lines.size(), 1u) << alpha;
    EXPECT_TRUE(hasLine(lines, r, alpha, 0.005, 0.002)) << alpha;
    EXPECT_EQ(lines.size(), 1u) << alpha;
  }
}

TEST_P(Lines, ARoomGivesItsVisibleWallsAndNothingElse) {
  const auto lines = extract(squareRoom(), Pose2D{}, 0.0);
  // In the robot frame at the origin the walls are r = 4 at α = 0, ±π/2; the wall behind
  // (α = π) lies outside the 260° field of view from the centre of the room.
  for (double alpha : {0.0, std::numbers::pi / 2, -std::numbers::pi / 2}) {
    EXPECT_TRUE(hasLine(lines, 4.0, alpha, 0.01, 0.005)) << alpha;
  }
  EXPECT_EQ(lines.size(), 3u);
  for (const Line& l : lines) EXPECT_NEAR(l.r, 4.0, 0.01);
}

TEST_P(Lines, CornersAreNotBridged) {
  // Seen from an off-centre pose, every line lies on one wall: no line cuts a corner.
  const Pose2D pose{1.5, 1.0, 2.0};
  const auto lines = extract(squareRoom(), pose, 0.0);
  for (const Line& l : lines) {
    const Line w = transformLine(l, pose);
    const bool on_wall = std::abs(w.r - 4.0) < 0.02 &&
                         std::abs(std::remainder(w.alpha, std::numbers::pi / 2)) < 0.01;
    EXPECT_TRUE(on_wall) << "r " << w.r << " alpha " << w.alpha;
  }
  EXPECT_GE(lines.size(), 3u);
}

TEST_P(Lines, NoisyRoomWithinEvaluationTolerances) {
  const Pose2D pose{-0.7, 0.4, -0.5};
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const auto lines = extract(squareRoom(), pose, 0.01, {}, seed);
    int on_walls = 0;
    for (const Line& l : lines) {
      const Line w = transformLine(l, pose);
      on_walls += std::abs(w.r - 4.0) < 0.05 &&
                  std::abs(std::remainder(w.alpha, std::numbers::pi / 2)) < 0.035;
    }
    EXPECT_EQ(on_walls, static_cast<int>(lines.size())) << "seed " << seed;
    EXPECT_GE(on_walls, 4) << "seed " << seed;
  }
}

// A 1.6 m wall 5 m ahead at σ = 0.03 m: about 12 points on its line, its direction known
// to about 0.023 rad (1.3°). Reported, it is within the evaluation's 2° most of the time; a
// bound on the direction's standard error below that (0.02 rad, before 2026-12-18) threw
// such walls away: split-and-merge, which drops a piece's end points, found 0 of 50
// (evaluation: walls >= 1 m found, 0.85 at σ = 0.03 m).
TEST_P(Lines, AShortFarWallAtHighNoiseIsMostlyFound) {
  SyntheticWorld world{{{{5.0, -0.8}, {5.0, 0.8}}}, {}};
  int found = 0;
  for (unsigned seed = 1; seed <= 50; ++seed) {
    found += hasLine(extract(world, Pose2D{}, 0.03, {}, seed), 5.0, 0.0);
  }
  EXPECT_GE(found, 30) << "of 50";
}

TEST_P(Lines, ReportsSupportAndResidual) {
  SyntheticWorld world{{{{2, -3}, {2, 3}}}, {}};
  const auto lines = extract(world, Pose2D{}, 0.02, {}, 7);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_GT(lines[0].npoints, 40);
  EXPECT_NEAR(lines[0].rms, 0.02, 0.007);
  // Endpoints lie on the wall near its visible ends (the sensor is 0.2 m ahead).
  EXPECT_NEAR(lines[0].p0.x(), 2.0, 0.05);
  EXPECT_NEAR(lines[0].p1.x(), 2.0, 0.05);
  EXPECT_GT(lines[0].length(), 4.0);
}

INSTANTIATE_TEST_SUITE_P(
    BothAlgorithms, Lines,
    ::testing::Values(
        Algorithm{"incremental", [](const std::vector<Segment>& s,
                                    const LineConfig& c) { return incrementalLines(s, c); }},
        Algorithm{"split_and_merge", [](const std::vector<Segment>& s,
                                        const LineConfig& c) { return splitAndMerge(s, c); }}),
    [](const auto& param_info) { return param_info.param.name; });

// Split-and-merge's merge step on a noise-free polyline: a wall bent by 1.8° between two
// 3 m pieces is split at the bend (its vertex is 4.7 cm off the chord, the tolerance 3.5 cm)
// and merged back (one line fits both within the tolerance, and their directions differ by
// less than merge_alpha, 2°); the 90° corners before and after it stay. Each merge compares
// the fits of the two pieces themselves, not of what follows them (a 5 m wall here).
TEST(SplitAndMerge, ASlightBendIsMergedAndTheCornersAroundItStay) {
  const double bend = 1.8 * std::numbers::pi / 180.0;
  const Vec2 p0(0, -1), p1(0, 0), p2(3, 0);
  const Vec2 p3 = p2 + 3.0 * Vec2(std::cos(bend), std::sin(bend));
  const Vec2 p4 = p3 + 5.0 * Vec2(-std::sin(bend), std::cos(bend));
  std::vector<Vec2> points;
  const std::vector<Vec2> corners{p0, p1, p2, p3, p4};
  for (std::size_t k = 0; k + 1 < corners.size(); ++k) {
    const Vec2 d = corners[k + 1] - corners[k];
    const int n = static_cast<int>(std::ceil(d.norm() / 0.02));
    for (int i = 0; i < n; ++i) points.push_back(corners[k] + d * (double(i) / n));
  }
  points.push_back(p4);
  LineConfig config;
  config.noise_sigma = 0.005;
  const auto lines = splitAndMerge(points, config);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_NEAR(lines[1].length(), 6.0, 0.1);  // the bent wall, 3 m + 3 m, as one line
  // Without the merge, the bend is a split: four lines.
  config.merge_alpha = 0.0;
  EXPECT_EQ(splitAndMerge(points, config).size(), 4u);
}

// A short wall after a long one: its piece (six points with the corner they share) is too
// short to lose its ends to the corner rule, wherever it starts in the segment, and is
// found.
TEST(SplitAndMerge, AShortWallLateInTheSegmentKeepsItsEndPoints) {
  std::vector<Vec2> points;
  for (int i = 0; i < 20; ++i) points.emplace_back(0.1 * i, 0.0);   // 1.9 m along x
  for (int i = 1; i <= 5; ++i) points.emplace_back(1.9, 0.07 * i);  // 0.35 m along y
  LineConfig config;
  config.noise_sigma = 0.005;
  const auto lines = splitAndMerge(points, config);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NEAR(lines[1].length(), 0.35, 0.01);
}

TEST(IncrementalLines, TheSeedsRuleOnNoiseFreeData) {
  // θmax = 0.0025 with no noise allowance, as in the seed: exact walls still come out whole.
  LineConfig seed_rule;
  seed_rule.theta_sigmas = 0.0;
  seed_rule.noise_sigma = 0.0;
  SyntheticWorld world{{{{3, -10}, {3, 1}}, {{3, 1}, {-5, 1}}}, {}};
  const Scan scan = makeScan(world, Pose2D{});
  const auto segments = splitSegments(scanPoints(scan, Pose2D{}), scan.angle_increment);
  const auto lines = incrementalLines(segments, seed_rule);
  EXPECT_TRUE(hasLine(lines, 3.0, 0.0, 0.005, 0.002));
  EXPECT_TRUE(hasLine(lines, 1.0, std::numbers::pi / 2, 0.005, 0.002));
  EXPECT_EQ(lines.size(), 2u);
}

}  // namespace
}  // namespace marblebot::perception
