// The camera's cone geometry on drawn cones: pixels and rays invert each other, three rays
// of a cone give that cone back, degenerate planes give none, and the outline and footprint
// in the image are what the cone's geometry says.
#include "perception/camera_cone.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <random>

#include "common/rng.h"

namespace marblebot::perception {
namespace {

CameraFrame frame() {
  CameraFrame f;
  f.width = 320;
  f.height = 240;
  f.fx = f.fy = 277.0;
  f.cx = 159.5;
  f.cy = 119.5;
  return f;
}

// A ray of the cone (axis, beta) at angle psi round it.
Ray onCone(const Ray& axis, double beta, double psi) {
  const Ray e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
  return std::cos(beta) * axis + std::sin(beta) * (std::cos(psi) * e1 + std::sin(psi) * e2);
}

Ray drawAxis(std::mt19937_64& rng) {  // in front of the camera, up to ~70° off its axis
  return Ray(1.0, uniform(rng, -2.5, 2.5), uniform(rng, -2.5, 2.5)).normalized();
}

TEST(CameraCone, PixelsAndRaysInvertEachOther) {
  const CameraFrame f = frame();
  std::mt19937_64 rng(1);
  for (int k = 0; k < 200; ++k) {
    const double u = uniform(rng, -50, 370), v = uniform(rng, -50, 290);
    cv::Point2d p;
    ASSERT_TRUE(pixelOf(f, pixelDirection(f, u, v), &p));
    EXPECT_NEAR(p.x, u, 1e-9);
    EXPECT_NEAR(p.y, v, 1e-9);
    ASSERT_TRUE(pixelOf(f, 3.0 * pixelRay(f, u, v), &p)) << "any length of the ray";
    EXPECT_NEAR(p.x, u, 1e-9);
    EXPECT_NEAR(p.y, v, 1e-9);
    EXPECT_NEAR(pixelRay(f, u, v).norm(), 1.0, 1e-12);
  }
  // Up and left in the camera frame are up and left in the image.
  EXPECT_GT(pixelDirection(f, 0, 0).y(), 0.0);
  EXPECT_GT(pixelDirection(f, 0, 0).z(), 0.0);
  cv::Point2d p;
  EXPECT_FALSE(pixelOf(f, Ray(0.0, 1.0, 0.0), &p)) << "sideways";
  EXPECT_FALSE(pixelOf(f, Ray(-1.0, 0.0, 0.0), &p)) << "behind";
}

TEST(CameraCone, InsideTheImageIsOffItsBorderPixels) {
  const CameraFrame f = frame();
  EXPECT_TRUE(insideImage(f, {1.0, 1.0}));
  EXPECT_TRUE(insideImage(f, {318.5, 238.5}));
  EXPECT_FALSE(insideImage(f, {0.0, 100.0}));
  EXPECT_FALSE(insideImage(f, {100.0, 0.0}));
  EXPECT_FALSE(insideImage(f, {319.0, 100.0}));
  EXPECT_FALSE(insideImage(f, {100.0, 239.0}));
}

TEST(CameraCone, ThreeRaysOfAConeGiveItBack) {
  std::mt19937_64 rng(2);
  for (int k = 0; k < 500; ++k) {
    const Ray axis = drawAxis(rng);
    const double beta = uniform(rng, 0.01, 0.6);
    const double psi = uniform(rng, 0.0, 2 * M_PI);
    const Ray a = onCone(axis, beta, psi), b = onCone(axis, beta, psi + uniform(rng, 0.5, 2.5)),
              c = onCone(axis, beta, psi + uniform(rng, 3.5, 5.8));
    // Any order of the three rays.
    for (const auto& fit : {coneThrough(a, b, c), coneThrough(c, a, b), coneThrough(b, a, c)}) {
      ASSERT_TRUE(fit.has_value()) << "cone " << k;
      EXPECT_NEAR((fit->axis - axis).norm(), 0.0, 1e-7) << "cone " << k;
      EXPECT_NEAR(fit->beta, beta, 1e-7) << "cone " << k;
    }
  }
}

TEST(CameraCone, AConeNotInFrontOfTheCameraIsNone) {
  std::mt19937_64 rng(3);
  for (int k = 0; k < 100; ++k) {
    const Ray axis = -drawAxis(rng);  // behind
    const double beta = uniform(rng, 0.05, 0.4);
    EXPECT_FALSE(
        coneThrough(onCone(axis, beta, 0.0), onCone(axis, beta, 2.0), onCone(axis, beta, 4.0)));
  }
  // A cone whose axis is square to the optical axis (x = 0) is not in front either.
  EXPECT_FALSE(coneFromPlane(Ray(0.0, 2.0, 0.0)));
}

TEST(CameraCone, APlaneWithNoConeGivesNone) {
  // m·d = 1 with |m| ≤ 1 has no cone of real half-angle (|m| = 1/cos β); exactly 1 would be
  // a cone of angle 0, a single ray.
  EXPECT_FALSE(coneFromPlane(Ray(1.0, 0.0, 0.0)));
  EXPECT_FALSE(coneFromPlane(Ray(0.6, 0.0, 0.0)));
  EXPECT_FALSE(coneFromPlane(Ray(0.0, 0.0, 0.0)));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(coneFromPlane(Ray(nan, 2.0, 0.0)));
  EXPECT_FALSE(coneFromPlane(Ray(inf, 0.0, 0.0)));
  const auto c = coneFromPlane(Ray(2.0, 0.0, 0.0));
  ASSERT_TRUE(c);
  EXPECT_NEAR((c->axis - Ray(1, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(c->beta, M_PI / 3, 1e-12);  // cos β = 1/2
  // Three rays in one plane through the camera: no cone.
  EXPECT_FALSE(coneThrough(Ray(1, 0, 0), Ray(1, 1, 0).normalized(), Ray(1, -1, 0).normalized()));
}

TEST(CameraCone, TheOutlineOfAConeOnTheOpticalAxisIsItsCircle) {
  const CameraFrame f = frame();
  for (double beta : {0.02, 0.1, 0.3}) {
    const Ray axis = pixelRay(f, f.cx, f.cy);
    const OutlineInImage out = outlineInImage(f, axis, beta);
    const double r = f.fx * std::tan(beta);
    // 72 samples: the perimeter of the inscribed 72-gon.
    EXPECT_NEAR(out.length, 72 * 2 * r * std::sin(M_PI / 72), 1e-6) << beta;
    EXPECT_LE(out.box.x, f.cx - r);
    EXPECT_GE(out.box.x, f.cx - r - 2);
    EXPECT_LE(out.box.y, f.cy - r);
    EXPECT_GE(out.box.y, f.cy - r - 2);
    EXPECT_GE(out.box.br().x, f.cx + r);
    EXPECT_LE(out.box.br().x, f.cx + r + 3);
    EXPECT_GE(out.box.br().y, f.cy + r);
    EXPECT_LE(out.box.br().y, f.cy + r + 3);
    double u, v, radius;
    projectCone(f, axis, beta, &u, &v, &radius);
    EXPECT_NEAR(u, f.cx, 1e-9);
    EXPECT_NEAR(v, f.cy, 1e-9);
    EXPECT_NEAR(radius, r, 1e-9);
  }
}

// Cut by an image edge through its centre, a cone keeps half its outline (to a sample's
// length) and its box ends at that edge; a cone wholly off the image, or behind the camera,
// has no outline there and an empty box. A narrow lens (fx 5000 px), so that a cone at the
// edge is still nearly the circle it is on the axis.
TEST(CameraCone, OnlyTheOutlineInsideTheImageCounts) {
  CameraFrame f = frame();
  f.fx = f.fy = 5000.0;
  const double beta = 0.01, r = f.fx * std::tan(beta);
  const double full = outlineInImage(f, pixelRay(f, f.cx, f.cy), beta).length;
  ASSERT_NEAR(full, 2 * M_PI * r, 0.01 * full);
  const OutlineInImage left = outlineInImage(f, pixelRay(f, 0.5, f.cy), beta);
  EXPECT_NEAR(left.length, 0.5 * full, 0.06 * full);
  EXPECT_EQ(left.box.x, 0);
  EXPECT_NEAR(left.box.width, r, 3.0);
  const OutlineInImage right = outlineInImage(f, pixelRay(f, f.width - 1.5, f.cy), beta);
  EXPECT_NEAR(right.length, 0.5 * full, 0.06 * full);
  EXPECT_EQ(right.box.br().x, f.width);
  const OutlineInImage top = outlineInImage(f, pixelRay(f, f.cx, 0.5), beta);
  EXPECT_NEAR(top.length, 0.5 * full, 0.06 * full);
  EXPECT_EQ(top.box.y, 0);
  const OutlineInImage low = outlineInImage(f, pixelRay(f, f.cx, f.height - 1.5), beta);
  EXPECT_NEAR(low.length, 0.5 * full, 0.06 * full);
  EXPECT_EQ(low.box.br().y, f.height);
  const OutlineInImage off = outlineInImage(f, pixelRay(f, -3 * r, f.cy), beta);
  EXPECT_EQ(off.length, 0.0);
  EXPECT_TRUE(off.box.empty());
  const OutlineInImage behind = outlineInImage(f, Ray(-1, 0, 0), beta);
  EXPECT_EQ(behind.length, 0.0);
  EXPECT_TRUE(behind.box.empty());
}

TEST(CameraCone, CoverageIsTheBlueShareOfTheFootprint) {
  const CameraFrame f = frame();
  const double beta = 0.1;
  const Ray axis = pixelRay(f, f.cx, f.cy);  // on the optical axis: a circle in the image
  const cv::Rect box = outlineInImage(f, axis, beta).box;
  cv::Mat mask(f.height, f.width, CV_8U, cv::Scalar(0));
  EXPECT_EQ(coverage(f, mask, axis, beta, box), 0.0);
  mask.setTo(255);
  EXPECT_EQ(coverage(f, mask, axis, beta, box), 1.0);
  // Blue only left of the cone's centre column: about half.
  mask.setTo(0);
  mask(cv::Rect(0, 0, 160, f.height)).setTo(255);
  EXPECT_NEAR(coverage(f, mask, axis, beta, box), 0.5, 0.08);
  // Blue only outside the cone (the box's corners): none of its footprint.
  mask.setTo(255);
  cv::circle(mask, {160, 120}, static_cast<int>(f.fx * std::tan(beta)) + 3, cv::Scalar(0),
             cv::FILLED);
  EXPECT_EQ(coverage(f, mask, axis, beta, box), 0.0);
  EXPECT_EQ(coverage(f, mask, axis, beta, cv::Rect()), 0.0) << "no footprint";
  EXPECT_EQ(coverage(f, mask, axis, beta, cv::Rect(0, 0, 10, 10)), 0.0) << "a box it misses";
}

}  // namespace
}  // namespace marblebot::perception
