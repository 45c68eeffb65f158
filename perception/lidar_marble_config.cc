#include "perception/lidar_marble_config.h"

#include <algorithm>
#include <cmath>

namespace marblebot::perception {

double LidarMarbleConfig::sectionRadius() const {
  const double dz = beam_height - sphere_radius;
  return std::sqrt(std::max(0.0, sphere_radius * sphere_radius - dz * dz));
}

// Floored, so that a σ of 0 cannot divide by zero.
double LidarMarbleConfig::noiseVariance() const {
  const double sigma = std::max(noise_sigma, 1e-4);
  return sigma * sigma;
}

// A short window leaves the free and the right-angled corner (tests 5, 5b) one or two degrees
// of freedom, so there the aligned corner carries the judgement and the circle must fit at
// least as well; at the sweep's edge the tests of the window's context have nothing on one
// side, so there it must fit clearly better.
double LidarMarbleConfig::alignedCornerBound(std::size_t points, bool at_sweep_edge) const {
  double bound = aligned_corner_chi2;
  if (points <= static_cast<std::size_t>(std::max(aligned_short_points, 0)))
    bound = std::max(bound, aligned_short_chi2);
  if (at_sweep_edge) bound = std::max(bound, aligned_edge_chi2);
  return bound;
}

}  // namespace marblebot::perception
