#include "perception/line_fit.h"

#include <cmath>
#include <numbers>

namespace marblebot::perception {

Vec2 Line::normal() const { return {std::cos(alpha), std::sin(alpha)}; }

double Line::distance(const Vec2& p) const { return normal().dot(p) - r; }

void normalise(double* r, double* alpha) {
  if (*r < 0.0) {
    *r = -*r;
    *alpha += std::numbers::pi;
  }
  *alpha = wrapAngle(*alpha);
}

void LineAccumulator::add(const Vec2& p) {
  if (n_ == 0) ref_ = p;
  const Eigen::Vector2d d = p - ref_;
  sum_ += d;
  sum_sq_ += d * d.transpose();
  ++n_;
}

void LineAccumulator::remove(const Vec2& p) {
  const Eigen::Vector2d d = p - ref_;
  sum_ -= d;
  sum_sq_ -= d * d.transpose();
  --n_;
}

Line LineAccumulator::fit() const {
  Line line;
  line.npoints = n_;
  if (n_ < 2) return line;
  const double n = n_;
  const Eigen::Vector2d mean = sum_ / n;
  // Centred scatter: S = Σ d dᵀ − n · mean meanᵀ.
  const Eigen::Matrix2d s = sum_sq_ - n * mean * mean.transpose();
  const double sxx = s(0, 0), syy = s(1, 1), sxy = s(0, 1);
  double alpha = 0.5 * std::atan2(-2.0 * sxy, syy - sxx);
  const Vec2 centroid = ref_ + mean;
  double r = centroid.x() * std::cos(alpha) + centroid.y() * std::sin(alpha);
  normalise(&r, &alpha);
  line.r = r;
  line.alpha = alpha;
  // The minimum of Σd² is the smaller eigenvalue of the scatter matrix.
  const double root = std::sqrt((sxx - syy) * (sxx - syy) + 4.0 * sxy * sxy);
  const double ss = std::max(0.0, 0.5 * (sxx + syy - root));
  line.rms = std::sqrt(ss / n);
  line.spread = std::sqrt(0.5 * (sxx + syy + root));
  return line;
}

double LineAccumulator::alphaSigma() const {
  if (n_ < 3) return 0.0;
  const double n = n_;
  const Eigen::Vector2d mean = sum_ / n;
  const Eigen::Matrix2d s = sum_sq_ - n * mean * mean.transpose();
  const double sxx = s(0, 0), syy = s(1, 1), sxy = s(0, 1);
  const double root = std::sqrt((sxx - syy) * (sxx - syy) + 4.0 * sxy * sxy);
  const double along = 0.5 * (sxx + syy + root);  // Σu², spread along the line
  const double across = std::max(0.0, 0.5 * (sxx + syy - root));
  const double sigma2 = across / (n - 2.0);
  return along > 0.0 ? std::sqrt(sigma2 / along) : 0.0;
}

Line fitLine(std::span<const Vec2> points) {
  LineAccumulator acc;
  for (const Vec2& p : points) acc.add(p);
  Line line = acc.fit();
  if (!points.empty()) {
    const Vec2 n = line.normal();
    line.p0 = points.front() - line.distance(points.front()) * n;
    line.p1 = points.back() - line.distance(points.back()) * n;
  }
  return line;
}

Line transformLine(const Line& line, const Pose2D& frame) {
  Line out = line;
  out.alpha = line.alpha + frame.theta;
  out.r = line.r + frame.x * std::cos(out.alpha) + frame.y * std::sin(out.alpha);
  normalise(&out.r, &out.alpha);
  out.p0 = toParent(frame, line.p0);
  out.p1 = toParent(frame, line.p1);
  return out;
}

}  // namespace marblebot::perception
