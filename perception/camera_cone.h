// A marble in the camera as a cone of rays. A sphere seen by a pinhole camera has for its
// outline the cone of rays tangent to it, around the direction of its centre with
// half-angle β = asin(R / D); in the image that cone is an ellipse (a circle on the optical
// axis). Here: rays through pixels, the cone through three rays, and the cone's outline and
// footprint in the image, all pure geometry (perception/camera_marbles.h fits and scores
// cones with them). Camera frame: x forward, y left, z up.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>

#include "perception/camera_frame.h"

namespace marblebot::perception {

using Ray = Eigen::Vector3d;

// The direction through pixel (u, v), not normalised (x = 1). Pixel (u, v) is centred at
// (u, v) in the coordinates of the principal point (the simulator's renderer and OpenCV's
// convention).
Ray pixelDirection(const CameraFrame& f, double u, double v);
Ray pixelRay(const CameraFrame& f, double u, double v);  // the same, unit length

// Where a ray meets the image plane, in pixels; false for a ray not in front of the camera.
bool pixelOf(const CameraFrame& f, const Ray& d, cv::Point2d* p);
// Strictly inside the image, off its border pixels.
bool insideImage(const CameraFrame& f, const cv::Point2d& p);

struct ConeFit {
  Ray axis;     // unit, in front of the camera (x > 0)
  double beta;  // half-angle, rad
};
// The cone whose rays d satisfy m·d = 1 (m = axis / cos β): none when |m| ≤ 1 (no such
// cone) or is not finite, or when the axis is not in front of the camera.
std::optional<ConeFit> coneFromPlane(const Ray& m);
// The cone through three unit rays: none for (nearly) coplanar rays.
std::optional<ConeFit> coneThrough(const Ray& a, const Ray& b, const Ray& c);

// The cone's outline as the image shows it, sampled ray by ray (an off-axis marble is an
// ellipse, and one near the image's side is much wider than fx·tan β / axis_x suggests):
// its length inside the image and the box of its footprint there.
struct OutlineInImage {
  double length = 0.0;  // px
  cv::Rect box;         // within the image; empty when the cone misses it
};
OutlineInImage outlineInImage(const CameraFrame& f, const Ray& axis, double beta);

// Blue fraction of the pixels inside the cone (in the image), on a grid of at most 16 × 16
// over the footprint's box (a step per axis: a sliver at the image's side is a few pixels
// wide and as tall as the marble). `mask` is the frame's blue mask (CV_8U, non-zero blue).
double coverage(const CameraFrame& f, const cv::Mat& mask, const Ray& axis, double beta,
                const cv::Rect& box);

// The cone as an approximate circle in the image: centre and radius in pixels.
void projectCone(const CameraFrame& f, const Ray& n, double beta, double* u, double* v,
                 double* radius);

}  // namespace marblebot::perception
