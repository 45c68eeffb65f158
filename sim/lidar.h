// The simulated 2D lidar: beams cast from the sensor through the Scene.
// Walls: exact ray/cell intersection on the occupancy grid (the same cells ODE's wall boxes
// cover). Marbles: exact ray/circle intersection with the sphere's section at beam height.
#pragma once

#include <random>
#include <vector>

#include "common/geometry.h"
#include "common/laser_scan.h"
#include "sim/lidar_config.h"
#include "sim/scene.h"

namespace marblebot::sim {

// A LaserScan of this lidar's geometry carrying `ranges` (utime and tick left 0).
LaserScan makeLaserScan(const LidarConfig& config, std::vector<float> ranges);

// Fills `ranges` (resized to config.beams) for a robot at `robot` (world frame).
// A beam with no return within range_max reads +infinity; a hit nearer than range_min
// reads range_min. Noise is drawn from `noise` when non-null and sigma > 0, and the
// noisy reading is clamped to [range_min, range_max].
void castScan(const Scene& scene, const Pose2D& robot, const LidarConfig& config,
              std::mt19937_64* noise, std::vector<float>* ranges);

// One beam from `origin` along `direction` (unit); the distance to the first wall or
// marble, or +infinity beyond `max_range`. `height` selects the marbles' section.
double castRay(const Scene& scene, const Vec2& origin, const Vec2& direction, double height,
               double max_range);

}  // namespace marblebot::sim
