// Hand-made sensor data for the perception unit tests: lidar sweeps from the shared test
// helper (test/support/synthetic_scan.h), and camera frames with marbles painted as their
// exact silhouettes.
#pragma once

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "common/geometry.h"
#include "perception/camera_marbles.h"
#include "perception/scan_points.h"
#include "test/support/synthetic_scan.h"

namespace marblebot::perception::testing {

using Vec3 = Eigen::Vector3d;

// The lidar sweeps: one helper for every part's tests (test/support/synthetic_scan.h).
using marblebot::testing::Disc;
using marblebot::testing::makeScan;
using marblebot::testing::rayDisc;
using marblebot::testing::rayWall;
using marblebot::testing::SyntheticWorld;
using marblebot::testing::Wall;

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
