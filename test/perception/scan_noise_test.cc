// The σ estimate from the sweep (perception/scan_noise.h) and the shipped configuration
// (perception/perception.yaml equals the code's defaults).
#include "perception/scan_noise.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "perception/pipeline.h"
#include "test/perception/synthetic.h"

namespace marblebot::perception {
namespace {

using testing::Disc;
using testing::SyntheticWorld;
using testing::Wall;

SyntheticWorld room() {
  SyntheticWorld w;
  w.walls = {{{-3, -2}, {5, -2}}, {{5, -2}, {5, 3}}, {{5, 3}, {-3, 3}}, {{-3, 3}, {-3, -2}}};
  return w;
}

std::vector<Segment> segmentsOf(const Scan& scan) {
  return splitSegments(scanPoints(scan, Pose2D{}), scan.angle_increment);
}

TEST(ScanNoise, EstimatesSigmaOfAWalledRoom) {
  for (double sigma : {0.005, 0.01, 0.02, 0.03}) {
    // Pooled over a few sweeps: one sweep's estimate scatters by about ±10 %.
    std::vector<Segment> all;
    for (unsigned seed = 1; seed <= 5; ++seed) {
      const auto s = segmentsOf(testing::makeScan(room(), Pose2D{0.3, 0.4, 0.2}, sigma, seed));
      all.insert(all.end(), s.begin(), s.end());
    }
    const NoiseEstimate e = estimateRangeNoise(all);
    EXPECT_GT(e.samples, 500);
    EXPECT_NEAR(e.sigma, sigma, 0.12 * sigma) << "sigma " << sigma;
  }
}

TEST(ScanNoise, OneSweepIsCloseEnough) {
  const auto s = segmentsOf(testing::makeScan(room(), Pose2D{0.3, 0.4, 0.2}, 0.03, 9));
  EXPECT_NEAR(estimateRangeNoise(s).sigma, 0.03, 0.3 * 0.03);
}

// The spread from sweep to sweep is what loosens or tightens every fit test of a sweep, and
// its upper tail is what lets a far block's corner pass for a marble. In a cluttered room
// (six marbles, two 1 m blocks, 200 sweeps at σ = 0.03, about 160 triples each) the trimmed
// mean of squares gives a 95th percentile of 1.16 σ and a median of 1.008 σ; the median of
// |residual| gave 1.23 σ and 1.022 σ (its outliers are the clutter, not the noise).
TEST(ScanNoise, ClutterBarelyWidensTheUpperTail) {
  SyntheticWorld w = room();
  w.discs = {{Vec2(2.0, 0.5)}, {Vec2(1.5, -1.2)},  {Vec2(-1.5, 1.8)},
             {Vec2(3.5, 2.0)}, {Vec2(-2.0, -1.0)}, {Vec2(4.0, -1.0)}};
  for (const Vec2& b : {Vec2(2.5, 1.5), Vec2(-1.0, -1.3)}) {
    const Vec2 c = b + Vec2(1, 0), d = b + Vec2(1, 1), e = b + Vec2(0, 1);
    w.walls.insert(w.walls.end(), {{b, c}, {c, d}, {d, e}, {e, b}});
  }
  std::vector<double> ratio;
  for (unsigned seed = 1; seed <= 200; ++seed) {
    const Pose2D pose{0.3, 0.4, 0.2 + 0.03 * seed};
    const auto s = segmentsOf(testing::makeScan(w, pose, 0.03, seed));
    ratio.push_back(estimateRangeNoise(s).sigma / 0.03);
  }
  std::sort(ratio.begin(), ratio.end());
  EXPECT_LE(ratio[190], 1.2) << "95th percentile of the estimate / σ";
  EXPECT_NEAR(ratio[100], 1.0, 0.015) << "median of the estimate / σ";
}

TEST(ScanNoise, NoiseFreeWallsGiveAlmostZero) {
  const auto s = segmentsOf(testing::makeScan(room(), Pose2D{0.3, 0.4, 0.2}, 0.0));
  EXPECT_LT(estimateRangeNoise(s).sigma, 1e-4);
}

TEST(ScanNoise, MarblesAndCornersDoNotInflateIt) {
  SyntheticWorld w = room();
  w.discs = {{Vec2(2.0, 0.5)}, {Vec2(1.5, -1.2)}, {Vec2(-1.5, 1.8)}};
  const auto s = segmentsOf(testing::makeScan(w, Pose2D{0.3, 0.4, 0.2}, 0.0));
  EXPECT_LT(estimateRangeNoise(s).sigma, 1e-3);
}

TEST(ScanNoise, SweepSigmaFloorsAndFallsBack) {
  const auto clean = segmentsOf(testing::makeScan(room(), Pose2D{0.3, 0.4, 0.2}, 0.0));
  NoiseConfig c;
  EXPECT_DOUBLE_EQ(sweepNoiseSigma(c, clean), c.min_sigma);
  EXPECT_DOUBLE_EQ(sweepNoiseSigma(c, {}), c.fixed_sigma);  // nothing to estimate from
  c.estimate = false;
  c.fixed_sigma = 0.02;
  EXPECT_DOUBLE_EQ(sweepNoiseSigma(c, clean), 0.02);
}

TEST(ScanNoise, PipelineUsesTheEstimate) {
  Pipeline pipeline;
  const ScanResult r =
      pipeline.processScan(0, testing::makeScan(room(), Pose2D{0.3, 0.4, 0.2}, 0.03, 3), {});
  EXPECT_NEAR(r.noise_sigma, 0.03, 0.3 * 0.03);
}

TEST(ShippedConfig, EqualsTheCodeDefaults) {
  const PipelineConfig shipped =
      loadPipelineConfig(std::string(MARBLEBOT_SOURCE_DIR) + "/perception/perception.yaml");
  const PipelineConfig code;
  EXPECT_EQ(shipped.line_algorithm, code.line_algorithm);
  EXPECT_EQ(shipped.noise.estimate, code.noise.estimate);
  EXPECT_EQ(shipped.expected_beams, code.expected_beams);
  EXPECT_EQ(shipped.expected_width, code.expected_width);
  EXPECT_EQ(shipped.expected_height, code.expected_height);
  EXPECT_EQ(shipped.lines.theta_max, code.lines.theta_max);
  EXPECT_EQ(shipped.lines.theta_sigmas, code.lines.theta_sigmas);
  EXPECT_EQ(shipped.lines.distance_base, code.lines.distance_base);
  EXPECT_EQ(shipped.lines.min_points, code.lines.min_points);
  EXPECT_EQ(shipped.lines.min_length, code.lines.min_length);
  EXPECT_EQ(shipped.lidar.sphere_radius, code.lidar.sphere_radius);
  EXPECT_EQ(shipped.lidar.min_points, code.lidar.min_points);
  EXPECT_EQ(shipped.camera.min_inliers, code.camera.min_inliers);
  EXPECT_EQ(shipped.fusion.gate, code.fusion.gate);
  EXPECT_EQ(shipped.fusion.confirm_hits, code.fusion.confirm_hits);
  EXPECT_EQ(shipped.fusion.drop_misses, code.fusion.drop_misses);
  EXPECT_EQ(shipped.fusion.camera_confirms, code.fusion.camera_confirms);
  EXPECT_EQ(shipped.fusion.camera_refute, code.fusion.camera_refute);
  EXPECT_EQ(shipped.fusion.candidate_confidence, code.fusion.candidate_confidence);
  EXPECT_EQ(shipped.map.resolution, code.map.resolution);
  EXPECT_EQ(shipped.map.width, code.map.width);
  EXPECT_EQ(shipped.map.height, code.map.height);
  EXPECT_EQ(shipped.map.origin, code.map.origin);
}

}  // namespace
}  // namespace marblebot::perception
