#include "perception/line_extraction.h"

#include <cmath>
#include <numbers>

namespace marblebot::perception {

std::vector<Vec2> robotPoints(const Segment& segment) {
  std::vector<Vec2> points;
  points.reserve(segment.size());
  for (const ScanPoint& p : segment) points.push_back(p.robot);
  return points;
}

double alphaSigma(const Line& line, double noise_sigma) {
  return line.spread > 0.0 ? std::max(line.rms, noise_sigma) / line.spread : INFINITY;
}

bool acceptLine(const Line& line, const LineConfig& config) {
  const double alpha_sigma = alphaSigma(line, config.noise_sigma);
  return line.npoints >= config.min_points && line.length() >= config.min_length &&
         line.rms <= config.distanceTolerance() && alpha_sigma <= config.max_alpha_sigma;
}

double directionDiff(double alpha_a, double alpha_b) {
  double d = std::abs(wrapAngle(alpha_a - alpha_b));
  if (d > 0.5 * std::numbers::pi) d = std::numbers::pi - d;
  return d;
}

}  // namespace marblebot::perception
