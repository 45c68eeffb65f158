// The lidar's range noise σ, estimated from the sweep itself. The fit tolerances of the
// line and marble detectors scale with σ; a fixed σ tuned for one sensor fails another
// (at σ = 0.03 m a tolerance set for 0.01 m splits every wall), and the true σ of a run is
// never known to the node. Along a wall, three consecutive beams see one straight line, so
// the middle beam's range minus the range at which its ray meets the chord through its
// neighbours is pure noise: n_i − (n_{i−1} + n_{i+1}) / 2 at normal incidence, of variance
// 1.5 σ². Corners and marble arcs are few beams of a sweep; a trimmed mean of squares (the
// 80 % smallest |residual|) is robust to them and spreads less than the median would.
#pragma once

#include <vector>

#include "perception/scan_points.h"

namespace marblebot::perception {

struct NoiseConfig {
  bool estimate = true;       // σ from each sweep (YAML lidar_noise_sigma: auto)
  double fixed_sigma = 0.01;  // m, used when estimate is false (YAML: a number)
  double min_sigma = 0.005;   // m, floor: below it the detectors' noise terms do not matter
  int min_samples = 20;       // fewer usable triples: fall back to fixed_sigma
};

struct NoiseEstimate {
  double sigma = 0.0;  // m
  int samples = 0;     // beam triples it rests on
};

// Robust σ of the range noise from every triple of consecutive points in the segments
// whose middle ray meets the chord of its neighbours at less than 60° of incidence (at
// grazing incidence the chord's own error is amplified along the ray).
NoiseEstimate estimateRangeNoise(const std::vector<Segment>& segments);

// The σ the detectors use for this sweep: the estimate (floored at min_sigma, or
// fixed_sigma when too few triples) or fixed_sigma when estimation is off.
double sweepNoiseSigma(const NoiseConfig& config, const std::vector<Segment>& segments);

}  // namespace marblebot::perception
