#include "perception/scan_noise.h"

#include <algorithm>
#include <cmath>

namespace marblebot::perception {
namespace {

// The point in the sensor frame (the range is measured from the sensor, not the robot).
Vec2 inSensorFrame(const ScanPoint& p) {
  return p.range * Vec2(std::cos(p.angle), std::sin(p.angle));
}

}  // namespace

NoiseEstimate estimateRangeNoise(const std::vector<Segment>& segments) {
  std::vector<double> residuals;
  for (const Segment& segment : segments) {
    for (std::size_t i = 1; i + 1 < segment.size(); ++i) {
      const Vec2 a = inSensorFrame(segment[i - 1]), b = inSensorFrame(segment[i + 1]);
      const Vec2 chord = b - a;
      if (chord.norm() < 1e-9) continue;
      const Vec2 normal = Vec2(-chord.y(), chord.x()).normalized();
      const Vec2 ray(std::cos(segment[i].angle), std::sin(segment[i].angle));
      const double cos_incidence = normal.dot(ray);
      if (std::abs(cos_incidence) < 0.5) continue;
      // The ray t · ray meets the chord where normal · (t · ray − a) = 0.
      const double t = normal.dot(a) / cos_incidence;
      residuals.push_back(std::abs(segment[i].range - t));
    }
  }
  NoiseEstimate estimate;
  estimate.samples = static_cast<int>(residuals.size());
  if (residuals.empty()) return estimate;
  // A trimmed mean of squares: the 80 % smallest |residual| (corners, wall ends and marble
  // arcs are in the rest), scaled by E[X² | |X| < z] = 1 − 2 z φ(z) / 0.8 = 0.43772 of a
  // normal cut at its 80 % point z = 1.28155. Its upper tail from sweep to sweep is
  // narrower than the median's (95th percentile at σ = 0.03: 1.16 σ against 1.23 σ in a
  // cluttered room, ScanNoise.ClutterBarelyWidensTheUpperTail), whose overestimates
  // loosened every fit test of their sweeps. At least one residual is kept.
  const std::size_t keep = std::max<std::size_t>(1, residuals.size() * 4 / 5);
  auto cut = residuals.begin() + static_cast<std::ptrdiff_t>(keep);
  std::nth_element(residuals.begin(), cut, residuals.end());
  double sum = 0.0;
  for (auto r = residuals.begin(); r != cut; ++r) sum += *r * *r;
  // s² = 1.5 σ² for the residual above.
  estimate.sigma = std::sqrt(sum / static_cast<double>(keep) / (0.43772 * 1.5));
  return estimate;
}

double sweepNoiseSigma(const NoiseConfig& config, const std::vector<Segment>& segments) {
  if (!config.estimate) return config.fixed_sigma;
  const NoiseEstimate estimate = estimateRangeNoise(segments);
  if (estimate.samples < config.min_samples) return config.fixed_sigma;
  return std::max(config.min_sigma, estimate.sigma);
}

}  // namespace marblebot::perception
