// Corner models for the lidar marble tests: how well two lines explain a window of scan
// points, as a sum of squared residuals (m²) to weigh against a circle's in units of σ²
// (perception/lidar_marbles.cc, tests 5 and 5b of docs/perception.md).
#pragma once

#include <span>

#include "common/geometry.h"

namespace marblebot::perception {

// SSE of the best two-line model, free angle: split at the point farthest from the chord
// (that point on either side); 0 when the window has fewer than 5 points (two lines fit
// four points exactly).
double twoLineSse(std::span<const Vec2> points);

// SSE of the best right-angled corner: two perpendicular lines, over every split with two
// points or more on each side; 0 below 4 points.
double rightCornerSse(std::span<const Vec2> points);

// SSE of the best right-angled corner with its faces along the building's axes (`axis`, a
// unit vector, and its quarter turn): two lines of fixed directions, the first through
// points[0, k) and the second through points[k, n), over every split k in [0, n] (a face
// may hold one point or none: a straight face along an axis is a corner too) and both ways
// round. Two parameters and the split, as many as the circle of the section radius.
double alignedCornerSse(std::span<const Vec2> points, const Vec2& axis);

}  // namespace marblebot::perception
