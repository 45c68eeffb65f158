#include "perception/camera_marbles.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>

namespace marblebot::perception {
namespace {

using Ray = Eigen::Vector3d;  // camera frame: x forward, y left, z up

struct Cone {
  Ray axis = Ray::UnitX();
  double beta = 0.0;  // half-angle, rad
};

Ray pixelRay(const CameraFrame& f, double u, double v) {
  // Pixel (u, v) is centred at (u, v) in the coordinates of the principal point (the
  // simulator's renderer and OpenCV's convention).
  return Ray(1.0, -(u - f.cx) / f.fx, -(v - f.cy) / f.fy).normalized();
}

std::optional<Cone> coneFromPlane(const Ray& m) {
  const double norm = m.norm();
  if (!std::isfinite(norm) || norm <= 1.0) return std::nullopt;
  Cone c;
  c.axis = m / norm;
  c.beta = std::acos(1.0 / norm);
  if (c.axis.x() <= 0.0) return std::nullopt;
  return c;
}

// Three rays on the outline fix the plane m·d = 1 that cuts the cone.
std::optional<Cone> coneThrough(const Ray& a, const Ray& b, const Ray& c) {
  Eigen::Matrix3d m;
  m.row(0) = a.transpose();
  m.row(1) = b.transpose();
  m.row(2) = c.transpose();
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(m);
  if (!lu.isInvertible()) return std::nullopt;
  return coneFromPlane(lu.solve(Ray::Ones()));
}

std::optional<Cone> coneLeastSquares(const std::vector<Ray>& rays,
                                     const std::vector<std::size_t>& use) {
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Ray b = Ray::Zero();
  for (std::size_t i : use) {
    a += rays[i] * rays[i].transpose();
    b += rays[i];
  }
  return coneFromPlane(a.ldlt().solve(b));
}

std::vector<std::size_t> inliersOf(const Cone& cone, const std::vector<Ray>& rays,
                                   const std::vector<bool>& used, double tolerance) {
  std::vector<std::size_t> in;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    if (used[i]) continue;
    const double angle = std::acos(std::clamp(rays[i].dot(cone.axis), -1.0, 1.0));
    if (std::abs(angle - cone.beta) < tolerance) in.push_back(i);
  }
  return in;
}

// The cone as an approximate circle in the image: centre and radius in pixels.
void projectCone(const CameraFrame& f, const Cone& cone, double* u, double* v, double* radius) {
  const Ray& n = cone.axis;
  *u = f.cx - f.fx * n.y() / n.x();
  *v = f.cy - f.fy * n.z() / n.x();
  *radius = f.fx * std::tan(cone.beta) / n.x();
}

// Blue fraction of the projected disc inside the image, sampled on a coarse grid.
double coverage(const cv::Mat& mask, double u, double v, double radius) {
  const double step = std::max(1.0, radius / 8.0);
  int inside = 0, blue = 0;
  for (double dv = -radius; dv <= radius; dv += step) {
    for (double du = -radius; du <= radius; du += step) {
      if (du * du + dv * dv > radius * radius) continue;
      const int x = static_cast<int>(std::lround(u + du));
      const int y = static_cast<int>(std::lround(v + dv));
      if (x < 0 || y < 0 || x >= mask.cols || y >= mask.rows) continue;
      ++inside;
      blue += mask.at<std::uint8_t>(y, x) != 0;
    }
  }
  return inside > 0 ? static_cast<double>(blue) / inside : 0.0;
}

}  // namespace

std::vector<CameraMarble> CameraMarbleDetector::detect(const CameraFrame& frame,
                                                       const Pose2D& robot) {
  std::vector<CameraMarble> marbles;
  if (frame.rgb == nullptr || frame.width <= 0 || frame.height <= 0) return marbles;
  const cv::Mat rgb(frame.height, frame.width, CV_8UC3, const_cast<std::uint8_t*>(frame.rgb),
                    static_cast<std::size_t>(frame.row_stride));
  cv::Mat hsv, mask;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  cv::inRange(hsv, cv::Scalar(config_.hue_min, config_.sat_min, config_.val_min),
              cv::Scalar(config_.hue_max, 255, 255), mask);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);

  const double tolerance = config_.inlier_px / frame.fx;
  const double offset = config_.edge_offset_px / frame.fx;
  const double rise = config_.sphere_radius - frame.mount_height;  // centre above the camera
  std::vector<Eigen::Vector3d> accepted_centres;
  for (const auto& contour : contours) {
    if (cv::contourArea(contour) < config_.min_blob_area) continue;
    std::vector<Ray> rays;
    for (const cv::Point& p : contour) {
      const bool border = p.x <= 0 || p.y <= 0 || p.x >= frame.width - 1 || p.y >= frame.height - 1;
      if (!border) rays.push_back(pixelRay(frame, p.x, p.y));
    }
    const bool touches_border = rays.size() < contour.size();
    std::vector<bool> used(rays.size(), false);
    const std::size_t n = rays.size();
    for (int found = 0; found < config_.max_per_blob && n >= 3; ++found) {
      // Hypotheses from triples spread along the contour at several scales.
      std::optional<Cone> best;
      std::size_t best_count = 0;
      for (std::size_t gap : {n / 3, n / 6, n / 12, n / 24}) {
        if (gap < 2) continue;
        const std::size_t stride = std::max<std::size_t>(1, n / 48);
        for (std::size_t i = 0; i < n; i += stride) {
          const std::size_t j = (i + gap) % n, k = (i + 2 * gap) % n;
          if (used[i] || used[j] || used[k]) continue;
          const auto cone = coneThrough(rays[i], rays[j], rays[k]);
          if (!cone) continue;
          const double distance = config_.sphere_radius / std::sin(cone->beta + offset);
          if (distance > config_.max_distance || distance < config_.sphere_radius) continue;
          const std::size_t count = inliersOf(*cone, rays, used, tolerance).size();
          if (count > best_count) best = cone, best_count = count;
        }
      }
      if (!best || best_count < static_cast<std::size_t>(config_.min_inliers)) break;
      // Refine on the inliers twice (the inlier set settles quickly).
      std::vector<std::size_t> in = inliersOf(*best, rays, used, tolerance);
      for (int round = 0; round < 2; ++round) {
        const auto refined = coneLeastSquares(rays, in);
        if (!refined) break;
        auto again = inliersOf(*refined, rays, used, tolerance);
        if (again.size() < in.size()) break;
        best = refined;
        in = std::move(again);
      }
      for (std::size_t i : in) used[i] = true;

      const double beta = best->beta + offset;
      const double distance = config_.sphere_radius / std::sin(beta);
      const Eigen::Vector3d centre = distance * best->axis;
      double u = 0, v = 0, radius_px = 0;
      projectCone(frame, {best->axis, beta}, &u, &v, &radius_px);
      // Support is judged against the part of the outline inside the image.
      int inside = 0;
      for (int k = 0; k < 72; ++k) {
        const double x = u + radius_px * std::cos(k * M_PI / 36),
                     y = v + radius_px * std::sin(k * M_PI / 36);
        inside += x > 0 && y > 0 && x < frame.width - 1 && y < frame.height - 1;
      }
      const double expected_outline = 2.0 * M_PI * radius_px * 0.9 * inside / 72.0;
      const bool supported =
          static_cast<double>(in.size()) >= config_.min_support * expected_outline;
      const bool on_floor =
          std::abs(centre.z() - rise) <= config_.height_tolerance + 0.04 * distance;
      const bool duplicate =
          std::any_of(accepted_centres.begin(), accepted_centres.end(),
                      [&](const auto& c) { return (c - centre).norm() < config_.sphere_radius; });
      if (!supported || !on_floor || duplicate || distance > config_.max_distance ||
          coverage(mask, u, v, radius_px) < config_.min_coverage) {
        continue;  // its inliers stay used: they cannot seed a better cone
      }
      accepted_centres.push_back(centre);
      CameraMarble m;
      m.robot = Vec2(frame.mount_x + centre.x(), centre.y());
      m.world = toParent(robot, m.robot);
      m.range = m.robot.norm();
      m.bearing = std::atan2(m.robot.y(), m.robot.x());
      m.distance = distance;
      m.u = u;
      m.v = v;
      m.radius_px = radius_px;
      m.inliers = static_cast<int>(in.size());
      m.touches_border = touches_border;
      marbles.push_back(m);
    }
  }
  return marbles;
}

}  // namespace marblebot::perception
