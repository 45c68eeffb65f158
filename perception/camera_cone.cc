#include "perception/camera_cone.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace marblebot::perception {

Ray pixelDirection(const CameraFrame& f, double u, double v) {
  return Ray(1.0, -(u - f.cx) / f.fx, -(v - f.cy) / f.fy);
}

Ray pixelRay(const CameraFrame& f, double u, double v) {
  return pixelDirection(f, u, v).normalized();
}

std::optional<ConeFit> coneFromPlane(const Ray& m) {
  const double norm = m.norm();
  if (!std::isfinite(norm) || norm <= 1.0) return std::nullopt;
  ConeFit c{m / norm, std::acos(1.0 / norm)};
  if (c.axis.x() <= 0.0) return std::nullopt;
  return c;
}

// Three rays on the outline fix the plane m·d = 1 that cuts the cone: m = M⁻¹·1 for the
// matrix M of the rays as rows, by Cramer's rule (M⁻¹ = adj M / det M, and the columns of
// adj M are b×c, c×a, a×b).
std::optional<ConeFit> coneThrough(const Ray& a, const Ray& b, const Ray& c) {
  const Ray bc = b.cross(c);
  const double det = a.dot(bc);
  if (!(std::abs(det) > 1e-15)) return std::nullopt;  // (nearly) coplanar rays
  return coneFromPlane((bc + c.cross(a) + a.cross(b)) / det);
}

bool pixelOf(const CameraFrame& f, const Ray& d, cv::Point2d* p) {
  if (!(d.x() > 1e-9)) return false;
  *p = cv::Point2d(f.cx - f.fx * d.y() / d.x(), f.cy - f.fy * d.z() / d.x());
  return true;
}

bool insideImage(const CameraFrame& f, const cv::Point2d& p) {
  return p.x > 0 && p.y > 0 && p.x < f.width - 1 && p.y < f.height - 1;
}

OutlineInImage outlineInImage(const CameraFrame& f, const Ray& axis, double beta) {
  constexpr int kSamples = 72;
  const Ray e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
  OutlineInImage out;
  double u0 = f.width, v0 = f.height, u1 = -1.0, v1 = -1.0;
  cv::Point2d previous;
  bool previous_inside = false, first_inside = false;
  cv::Point2d first;
  for (int k = 0; k < kSamples; ++k) {
    const double psi = 2.0 * M_PI * k / kSamples;
    const Ray d =
        std::cos(beta) * axis + std::sin(beta) * (std::cos(psi) * e1 + std::sin(psi) * e2);
    cv::Point2d p;
    const bool seen = pixelOf(f, d, &p);
    const bool inside = seen && insideImage(f, p);
    if (seen) {
      u0 = std::min(u0, p.x), v0 = std::min(v0, p.y);
      u1 = std::max(u1, p.x), v1 = std::max(v1, p.y);
    }
    if (inside && previous_inside) out.length += cv::norm(p - previous);
    if (k == 0) first = p, first_inside = inside;
    previous = p, previous_inside = inside;
  }
  if (previous_inside && first_inside) out.length += cv::norm(first - previous);
  if (u1 >= u0 && v1 >= v0) {
    // Clamped to the image before the cast: a cone far off it projects to any size.
    auto column = [&](double u) { return static_cast<int>(std::clamp(u, 0.0, 1.0 * f.width)); };
    auto row = [&](double v) { return static_cast<int>(std::clamp(v, 0.0, 1.0 * f.height)); };
    out.box = cv::Rect(cv::Point(column(std::floor(u0)), row(std::floor(v0))),
                       cv::Point(column(std::ceil(u1) + 1.0), row(std::ceil(v1) + 1.0)));
  }
  return out;
}

double coverage(const CameraFrame& f, const cv::Mat& mask, const Ray& axis, double beta,
                const cv::Rect& box) {
  if (box.empty()) return 0.0;
  const double step_x = std::max(1.0, box.width / 16.0), step_y = std::max(1.0, box.height / 16.0);
  const double cos2_beta = std::cos(beta) * std::cos(beta);
  int inside = 0, blue = 0;
  for (double y = box.y; y < box.y + box.height; y += step_y) {
    for (double x = box.x; x < box.x + box.width; x += step_x) {
      const int px = static_cast<int>(x), py = static_cast<int>(y);
      // Inside the cone: d·axis ≥ |d| cos β, for the pixel's ray d unnormalised.
      const Ray d = pixelDirection(f, px, py);
      const double along = d.dot(axis);
      if (along <= 0.0 || along * along < cos2_beta * d.squaredNorm()) continue;
      ++inside;
      blue += mask.at<std::uint8_t>(py, px) != 0;
    }
  }
  return inside > 0 ? static_cast<double>(blue) / inside : 0.0;
}

void projectCone(const CameraFrame& f, const Ray& n, double beta, double* u, double* v,
                 double* radius) {
  *u = f.cx - f.fx * n.y() / n.x();
  *v = f.cy - f.fy * n.z() / n.x();
  *radius = f.fx * std::tan(beta) / n.x();
}

}  // namespace marblebot::perception
