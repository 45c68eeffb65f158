#include "planning/coverage.h"

#include <algorithm>

namespace marblebot::planning {

SeenGrid::SeenGrid(const GridMap& grid) : grid_(&grid), seen_(grid.cells().size(), 0) {}

void SeenGrid::look(const Pose2D& pose, const SensorFootprint& sensors) {
  auto mark = [this](int index) { seen_[static_cast<std::size_t>(index)] = 1; };
  const Vec2 at(pose.x, pose.y);
  castVisible(*grid_, at, pose.theta, sensors.lidar_fov, sensors.lidar_range, sensors.ray_step,
              mark);
  castVisible(*grid_, at, pose.theta, sensors.camera_fov, sensors.camera_range, sensors.ray_step,
              mark);
}

std::vector<int> SeenGrid::unseenInView(const Pose2D& pose, const SensorFootprint& sensors) const {
  std::vector<int> cells;
  std::vector<std::uint8_t> taken;  // sparse use; one byte per cell is cheaper than a set
  auto collect = [&](int index) {
    const auto i = static_cast<std::size_t>(index);
    if (seen_[i] != 0) return;
    if (taken.empty()) taken.assign(seen_.size(), 0);
    if (taken[i] != 0) return;
    taken[i] = 1;
    cells.push_back(index);
  };
  const Vec2 at(pose.x, pose.y);
  castVisible(*grid_, at, pose.theta, sensors.lidar_fov, sensors.lidar_range, sensors.ray_step,
              collect);
  castVisible(*grid_, at, pose.theta, sensors.camera_fov, sensors.camera_range, sensors.ray_step,
              collect);
  return cells;
}

void SeenGrid::markAll(const std::vector<int>& cells) {
  for (const int index : cells) seen_[static_cast<std::size_t>(index)] = 1;
}

void SeenGrid::lookAround(const Vec2& position, double range, double ray_step) {
  castVisible(*grid_, position, 0.0, 2.0 * M_PI, range, ray_step,
              [this](int index) { seen_[static_cast<std::size_t>(index)] = 1; });
}

double SeenGrid::coverage(const std::vector<int>& cells) const {
  if (cells.empty()) return 1.0;
  const auto n = std::count_if(cells.begin(), cells.end(), [this](int i) { return seen(i); });
  return static_cast<double>(n) / static_cast<double>(cells.size());
}

std::size_t SeenGrid::countSeen() const {
  return static_cast<std::size_t>(std::count(seen_.begin(), seen_.end(), 1));
}

}  // namespace marblebot::planning
