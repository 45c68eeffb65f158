// Exact ray casting in the plane, shared by the lidar and the camera: walls by grid
// traversal over the occupancy grid, marbles by ray/circle intersection.
#pragma once

#include "common/geometry.h"
#include "common/grid_map.h"

namespace marblebot::sim {

// Which kind of cell face a ray entered its wall cell through. kXFace: a face normal to x
// (the ray crossed a vertical grid line); kYFace: normal to y; kInside: the ray started in
// a wall cell (or outside the image, which is all wall); kNone: no wall within range.
enum class WallFace { kNone, kXFace, kYFace, kInside };

struct WallHit {
  double distance;  // along the unit direction, m; +infinity when face == kNone
  WallFace face;
};

// Amanatides–Woo traversal of `grid` from `origin` along the unit vector `direction`,
// stopping at the first occupied cell (everything outside the image is wall) or once the
// next cell would start beyond `max_range`. Cost grows with max_range / resolution only.
WallHit castGridRay(const GridMap& grid, const Vec2& origin, const Vec2& direction,
                    double max_range);

// Distance along the unit `direction` from `origin` to the first crossing of the circle
// (`centre`, `radius`), or +infinity when the ray misses it. 0 when origin is inside.
double rayCircleDistance(const Vec2& origin, const Vec2& direction, const Vec2& centre,
                         double radius);

// The radius of the horizontal section at `height` of a sphere of `radius` resting on the
// floor (centre at z = radius); 0 when the plane misses the sphere (|height − r| ≥ r).
double sphereSectionRadius(double radius, double height);

}  // namespace marblebot::sim
