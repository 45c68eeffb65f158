// Hand-made sensor data for the perception unit tests: a 200-beam sweep cast against
// straight walls and circles by exact ray intersection, with optional Gaussian noise, and
// camera frames with marbles drawn as discs by cv::circle.
#pragma once

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

#include "common/geometry.h"
#include "perception/camera_marbles.h"
#include "perception/scan_points.h"
#include "sim/lidar_config.h"

namespace marblebot::perception::testing {

using Vec3 = Eigen::Vector3d;

struct Wall {
  Vec2 a, b;
};
struct Disc {
  Vec2 centre;
  double radius = 0.49;
};

struct SyntheticWorld {
  std::vector<Wall> walls;
  std::vector<Disc> discs;
};

inline double rayWall(const Vec2& o, const Vec2& d, const Wall& w) {
  const Vec2 e = w.b - w.a;
  const double den = d.x() * e.y() - d.y() * e.x();
  if (std::abs(den) < 1e-12) return std::numeric_limits<double>::infinity();
  const Vec2 ao = w.a - o;
  const double t = (ao.x() * e.y() - ao.y() * e.x()) / den;
  const double s = (ao.x() * d.y() - ao.y() * d.x()) / den;
  return t > 0 && s >= 0 && s <= 1 ? t : std::numeric_limits<double>::infinity();
}

inline double rayDisc(const Vec2& o, const Vec2& d, const Disc& c) {
  const Vec2 oc = o - c.centre;
  const double b = oc.dot(d), cc = oc.squaredNorm() - c.radius * c.radius;
  const double disc = b * b - cc;
  if (disc < 0) return std::numeric_limits<double>::infinity();
  const double t = -b - std::sqrt(disc);
  return t > 0 ? t : std::numeric_limits<double>::infinity();
}

// The default lidar of the reference robot (200 beams over 260°, mount 0.2 m ahead).
inline Scan makeScan(const SyntheticWorld& world, const Pose2D& robot, double sigma = 0.0,
                     unsigned seed = 1, int beams = 200) {
  Scan scan;
  sim::LidarConfig lidar;  // the simulated lidar's geometry, from its one place
  lidar.beams = beams;
  scan.angle_min = lidar.angle_min;
  scan.angle_increment = lidar.angleIncrement();
  scan.range_min = lidar.range_min;
  scan.range_max = lidar.range_max;
  scan.mount = Vec2(lidar.mount_x, 0.0);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma > 0 ? sigma : 1.0);
  const Vec2 origin = toParent(robot, scan.mount);
  for (int i = 0; i < beams; ++i) {
    const double a = robot.theta + scan.angle_min + scan.angle_increment * i;
    const Vec2 d(std::cos(a), std::sin(a));
    double t = std::numeric_limits<double>::infinity();
    for (const Wall& w : world.walls) t = std::min(t, rayWall(origin, d, w));
    for (const Disc& c : world.discs) t = std::min(t, rayDisc(origin, d, c));
    if (t > scan.range_max) {
      scan.ranges.push_back(std::numeric_limits<float>::infinity());
      continue;
    }
    if (sigma > 0) t += noise(rng);
    scan.ranges.push_back(static_cast<float>(std::clamp(t, scan.range_min, scan.range_max)));
  }
  return scan;
}

// A 320 × 240 frame of the reference camera: grey floor and wall, nothing blue.
struct SyntheticImage {
  cv::Mat rgb{240, 320, CV_8UC3, cv::Scalar(128, 128, 128)};
  double fx = 160.0 / std::tan(1.047 / 2.0);
  CameraFrame frame() const {
    CameraFrame f;
    f.width = rgb.cols;
    f.height = rgb.rows;
    f.row_stride = static_cast<int>(rgb.step);
    f.fx = f.fy = fx;
    f.cx = 0.5 * rgb.cols;
    f.cy = 0.5 * rgb.rows;
    f.mount_x = 0.2;
    f.mount_height = 0.35;
    f.rgb = rgb.data;
    return f;
  }
  // Where a marble at `distance` (camera to centre, m) and `bearing` (rad, left +) appears,
  // for a sphere of radius 0.5 resting on the floor; returns centre and radius in pixels.
  cv::Vec3d project(double distance, double bearing) const {
    const double rise = 0.5 - 0.35;
    const double horizontal = std::sqrt(distance * distance - rise * rise);
    const double x = horizontal * std::cos(bearing), y = horizontal * std::sin(bearing);
    const double u = 160.0 - fx * y / x, v = 120.0 - fx * rise / x;
    const double beta = std::asin(0.5 / distance);
    return {u, v, fx * std::tan(beta) / (x / distance)};
  }
  // Paints the exact silhouette of the sphere (every pixel whose ray passes within the
  // sphere's angular radius of its centre) in one flat colour: later marbles cover earlier
  // ones, as a nearer marble would. The detector must not depend on shading.
  void drawMarble(double distance, double bearing, cv::Scalar rgb_colour = {0, 0, 204}) {
    const double rise = 0.5 - 0.35;
    const double horizontal = std::sqrt(distance * distance - rise * rise);
    const Vec3 centre(horizontal * std::cos(bearing), horizontal * std::sin(bearing), rise);
    const Vec3 axis = centre.normalized();
    const double cos_beta = std::cos(std::asin(0.5 / distance));
    for (int v = 0; v < rgb.rows; ++v) {
      for (int u = 0; u < rgb.cols; ++u) {
        const Vec3 ray = Vec3(1.0, -(u - 160.0) / fx, -(v - 120.0) / fx).normalized();
        if (ray.dot(axis) >= cos_beta) {
          rgb.at<cv::Vec3b>(v, u) =
              cv::Vec3b(static_cast<uchar>(rgb_colour[0]), static_cast<uchar>(rgb_colour[1]),
                        static_cast<uchar>(rgb_colour[2]));
        }
      }
    }
  }
};

}  // namespace marblebot::perception::testing
