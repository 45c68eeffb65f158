// The outline of a sphere resting on the floor, seen by a level camera. A sphere of known
// radius R whose centre lies at a known height h above the camera has two free parameters,
// the centre's (x, y); its outline is the cone of rays d tangent to it, around the axis
// C/|C| with half-angle asin(R/|C|). A cone with a free axis and half-angle (three
// parameters) is poorly fixed by a short arc of outline (a marble cut by the image's edge or
// behind a nearer one): on a sixth of the outline with half a pixel of error its range is off
// by metres, the floor-constrained fit by a few centimetres (test/perception). The
// simulator's camera is level (its optical axis is the robot's heading); a camera that pitched
// would need its pitch in `rise`'s place.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>

namespace marblebot::perception {

struct FloorSphere {
  double radius = 0.5;  // m
  double rise = 0.15;   // m, the centre's height above the camera (radius − mount height)
};

// The half-angle of the outline seen from the camera, asin(R/|C|), less `offset` (rad: the
// contour pixels lie inside the true edge by about that much).
double floorSphereHalfAngle(const FloorSphere& sphere, const Eigen::Vector3d& centre,
                            double offset);

// Gauss–Newton on the centre's (x, y), from `centre`, on the angle residuals
// ∠(ray, axis) − (asin(R/|C|) − offset) of rays[i] for i in `use` (to first order in the
// residual, which is a pixel or two for the rays of an outline). False (centre unchanged)
// when the problem is degenerate or the fit leaves the region where the model holds (the
// camera inside the sphere, the centre behind the camera).
bool refineFloorSphere(const FloorSphere& sphere, std::span<const Eigen::Vector3d> rays,
                       std::span<const std::uint32_t> use, double offset, Eigen::Vector3d* centre,
                       int iterations = 6);

}  // namespace marblebot::perception
