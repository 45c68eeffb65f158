// What both line extractors share: their tuning and the final filtering of candidates.
#pragma once

#include <vector>

#include "perception/line_fit.h"
#include "perception/scan_points.h"

namespace marblebot::perception {

struct LineConfig {
  double noise_sigma = 0.01;     // m, expected range noise: sets the distance tolerance
  double distance_base = 0.02;   // m, tolerance at zero noise
  double distance_sigmas = 3.0;  // tolerance = distance_base + distance_sigmas × noise_sigma
  double theta_max = 0.0025;     // rad, the seed's bound on the change of α per added point
  double theta_sigmas = 3.0;     // ... plus this many standard errors of α (0 = the seed's rule)
  int seed_points = 5;           // incremental: points in the starting window
  int min_points = 5;            // a reported line has at least this many points
  double min_length = 0.25;      // m
  double merge_alpha = 0.035;    // rad, split-and-merge: neighbours closer than this may merge
  // A line is reported only when its direction is known to this standard error
  // (max(rms, noise) / sqrt(Σu²)): short lines of few noisy points are guesses.
  double max_alpha_sigma = 0.03;  // rad (1.7°)

  double distanceTolerance() const { return distance_base + distance_sigmas * noise_sigma; }
};

// Robot-frame positions of a segment's points.
std::vector<Vec2> robotPoints(const Segment& segment);

// Standard error of a fitted line's direction, max(rms, noise) / sqrt(Σu²), in rad
// (infinite for a line with no spread).
double alphaSigma(const Line& line, double noise_sigma);

// True when a candidate line is kept (enough points, long enough, residual small).
bool acceptLine(const Line& line, const LineConfig& config);

// |α_a − α_b| for line directions, modulo π (a line and its flipped normal agree).
double directionDiff(double alpha_a, double alpha_b);

}  // namespace marblebot::perception
