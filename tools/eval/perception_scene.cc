#include "tools/eval/perception_scene.h"

#include "common/rng.h"
#include "sim/marble_spawn.h"

namespace marblebot::perception::eval {

std::vector<sim::SceneMarble> placeMarbles(const World& world, const FreeSpace& free,
                                           std::mt19937_64& rng, const Pose2D& robot,
                                           int extra_near) {
  const double r = world.marbles.radius;
  World posed = world;
  posed.robot_start = robot;
  sim::SpawnRules rules;
  rules.count = world.marbles.count;
  rules.radius = r;
  std::vector<sim::SceneMarble> marbles = sim::spawnMarbles(posed, rules, rng());
  auto fits = [&](const Vec2& p) {
    if ((p - robot.position()).norm() < r + rules.start_keepout) return false;
    for (const auto& m : marbles)
      if ((m.position - p).norm() < 2 * r + rules.margin) return false;
    return true;
  };
  const Vec2 centre = robot.position();
  const ClearanceBand wall = free.wallBand(r);
  for (int k = 0, tries = 0; k < extra_near && tries < 200; ++tries) {
    const bool at_wall = k % 2 == 1;
    const ClearanceBand band = at_wall ? wall : ClearanceBand{r + 0.05, 1e9};
    auto p = free.sample(rng, band.lo, band.hi, &centre, 8.0);
    if (p && fits(*p)) {
      marbles.push_back({static_cast<int>(marbles.size()), *p, r});
      ++k;
    }
  }
  return marbles;
}

sim::Scene sceneOf(const World& world, const std::vector<sim::SceneMarble>& marbles) {
  sim::Scene s;
  s.walls = &world.grid;
  s.wall_height = world.wall_height;
  s.marbles = marbles;
  return s;
}

CameraFrame toFrame(const sim::CameraConfig& c, const sim::RgbImage& image) {
  CameraFrame f;
  f.width = image.width;
  f.height = image.height;
  f.row_stride = 3 * image.width;
  f.fx = c.fx();
  f.fy = c.fy();
  f.cx = c.cx();
  f.cy = c.cy();
  f.mount_x = c.mount_x;
  f.mount_height = c.mount_height;
  f.rgb = image.rgb.data();
  return f;
}

PoseData renderPose(const World& world, const WallTruth& walls,
                    const std::vector<sim::SceneMarble>& marbles, const Pose2D& pose,
                    const sim::LidarConfig& lidar, const sim::CameraConfig& camera,
                    std::uint64_t noise_seed, bool render_camera) {
  PoseData d;
  const sim::Scene scene = sceneOf(world, marbles);
  std::mt19937_64 noise_rng(noise_seed);
  std::vector<float> ranges;
  sim::castScan(scene, pose, lidar, &noise_rng, &ranges);
  d.scan = sim::makeLaserScan(lidar, ranges);

  // The noise-free sweep: which wall line or marble each beam hits.
  sim::LidarConfig exact = lidar;
  exact.noise_sigma = 0.0;
  sim::castScan(scene, pose, exact, nullptr, &ranges);
  const Vec2 sensor = toParent(pose, Vec2(lidar.mount_x, 0.0));
  std::vector<Vec2> hits;
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    if (!std::isfinite(ranges[i])) continue;
    const double a = pose.theta + lidar.angle_min + lidar.angleIncrement() * double(i);
    hits.push_back(sensor + double(ranges[i]) * Vec2(std::cos(a), std::sin(a)));
  }
  std::vector<TruthMarble> truth;
  for (const auto& m : marbles) {
    const double dz = lidar.mount_height - m.radius;
    truth.push_back({m.id, m.position, std::sqrt(std::max(0.0, m.radius * m.radius - dz * dz))});
  }
  d.hits = classifyHits(walls, hits, truth);
  if (!render_camera) return d;

  sim::CameraTruth camera_truth;
  sim::renderCamera(scene, pose, camera, &d.image, &camera_truth);
  for (int id : camera_truth.marble_id)
    if (id >= 0) d.marble_pixels[id]++;
  return d;
}

}  // namespace marblebot::perception::eval
