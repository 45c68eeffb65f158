#include "sim/lidar.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "common/rng.h"
#include "sim/ray_casting.h"

namespace marblebot::sim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Lowers `nearest[i]` to the distance of the marble's section circle for every beam whose
// angle can see it. Only the beams inside the circle's angular extent are tested, so a
// marble costs a handful of exact intersections instead of one per beam.
void castMarble(const Vec2& circle, double section_radius, const Vec2& origin,
                double sensor_heading, const LidarConfig& config, std::vector<double>* nearest) {
  const Vec2 offset = circle - origin;
  const double distance = offset.norm();
  if (distance - section_radius > config.range_max) return;  // cannot be reached
  if (distance <= section_radius) {                          // sensor inside the marble
    std::fill(nearest->begin(), nearest->end(), 0.0);
    return;
  }
  const double bearing = wrapAngle(std::atan2(offset.y(), offset.x()) - sensor_heading);
  const double half_width = std::asin(section_radius / distance);
  const int last = config.beams - 1;
  if (last == 0) {  // a single beam, at angle_min
    const double angle = sensor_heading + config.angle_min;
    const double d =
        rayCircleDistance(origin, Vec2(std::cos(angle), std::sin(angle)), circle, section_radius);
    (*nearest)[0] = std::min((*nearest)[0], d);
    return;
  }
  const double increment = config.angleIncrement();
  // The angular interval may straddle ±π; try it at its place and shifted by one turn.
  for (const double shift : {-2.0 * std::numbers::pi, 0.0, 2.0 * std::numbers::pi}) {
    const double lo = bearing - half_width + shift;
    const double hi = bearing + half_width + shift;
    if (hi < config.angle_min || lo > config.angle_max) continue;
    // One beam of margin on each side; the exact test below decides.
    const int first =
        std::max(0, static_cast<int>(std::floor((lo - config.angle_min) / increment)));
    const int end =
        std::min(last, static_cast<int>(std::ceil((hi - config.angle_min) / increment)));
    for (int i = first; i <= end; ++i) {
      const double angle = sensor_heading + config.angle_min + i * increment;
      const Vec2 direction(std::cos(angle), std::sin(angle));
      const double d = rayCircleDistance(origin, direction, circle, section_radius);
      (*nearest)[i] = std::min((*nearest)[i], d);
    }
  }
}

Pose2D sensorPose(const Pose2D& robot, const LidarConfig& config) {
  return compose(robot, Pose2D{config.mount_x, 0.0, 0.0});
}

}  // namespace

void castScan(const Scene& scene, const Pose2D& robot, const LidarConfig& config,
              std::mt19937_64* noise, std::vector<float>* ranges) {
  const int beams = std::max(config.beams, 0);
  ranges->assign(beams, std::numeric_limits<float>::infinity());
  if (beams == 0) return;
  // A non-finite pose (a physics blow-up) sees nothing rather than undefined cells.
  if (!std::isfinite(robot.x) || !std::isfinite(robot.y) || !std::isfinite(robot.theta)) return;
  const Pose2D sensor = sensorPose(robot, config);
  const Vec2 origin = sensor.position();

  std::vector<double> nearest(beams, kInf);
  for (const SceneMarble& marble : scene.marbles) {
    const double section = sphereSectionRadius(marble.radius, config.mount_height);
    if (section > 0.0) castMarble(marble.position, section, origin, sensor.theta, config, &nearest);
  }

  // The project's own normal draw (common/rng.h), not std::normal_distribution, whose
  // numbers differ between standard libraries: same seed => same scan everywhere.
  const bool noisy = noise != nullptr && config.noise_sigma > 0.0;
  const double increment = beams > 1 ? config.angleIncrement() : 0.0;
  for (int i = 0; i < beams; ++i) {
    double range = nearest[i];
    if (scene.walls != nullptr) {
      const double angle = sensor.theta + config.angle_min + i * increment;
      const Vec2 direction(std::cos(angle), std::sin(angle));
      // A marble hit bounds the traversal: walls behind it cannot be the first return.
      const WallHit wall =
          castGridRay(*scene.walls, origin, direction, std::min(range, config.range_max));
      range = std::min(range, wall.distance);
    }
    if (!(range <= config.range_max)) continue;  // no return: stays +infinity
    range = std::max(range, config.range_min);
    if (noisy)
      range = std::clamp(range + config.noise_sigma * standardNormal(*noise), config.range_min,
                         config.range_max);
    (*ranges)[i] = static_cast<float>(range);
  }
}

double castRay(const Scene& scene, const Vec2& origin, const Vec2& direction, double height,
               double max_range) {
  double nearest = kInf;
  for (const SceneMarble& marble : scene.marbles) {
    const double section = sphereSectionRadius(marble.radius, height);
    if (section <= 0.0) continue;
    if ((marble.position - origin).norm() - section > max_range) continue;
    nearest = std::min(nearest, rayCircleDistance(origin, direction, marble.position, section));
  }
  if (scene.walls != nullptr) {
    nearest = std::min(
        nearest,
        castGridRay(*scene.walls, origin, direction, std::min(nearest, max_range)).distance);
  }
  return nearest <= max_range ? nearest : kInf;
}

LaserScan makeLaserScan(const LidarConfig& config, std::vector<float> ranges) {
  LaserScan scan;
  scan.angle_min = config.angle_min;
  scan.angle_increment = config.angleIncrement();
  scan.range_min = config.range_min;
  scan.range_max = config.range_max;
  scan.mount = Vec2(config.mount_x, 0.0);
  scan.mount_height = config.mount_height;
  scan.ranges = std::move(ranges);
  return scan;
}

}  // namespace marblebot::sim
