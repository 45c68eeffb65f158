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

}  // namespace marblebot::perception
