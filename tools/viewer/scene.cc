#include "tools/viewer/scene.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace marblebot::viewer {

void SceneBuilder::onPose(const pose2d_t& m) {
  ++scene_.messages;
  scene_.pose = Pose2D{m.x, m.y, m.theta};
  scene_.sim_utime = std::max(scene_.sim_utime, m.utime);
  if (scene_.first_utime < 0) scene_.first_utime = m.utime;
  const Vec2 p(m.x, m.y);
  if (scene_.trail.empty() || (scene_.trail.back() - p).norm() >= kTrailStep) {
    scene_.trail.push_back(p);
  }
}

void SceneBuilder::onScan(const laser_scan_t& m) {
  ++scene_.messages;
  scene_.rays.clear();
  if (!scene_.pose) return;
  const Pose2D sensor = compose(*scene_.pose, Pose2D{m.mount_x, m.mount_y, 0.0});
  for (int i = 0; i < m.nranges; ++i) {
    const double r = m.ranges[i];
    if (!std::isfinite(r)) continue;
    const double a = m.angle_min + i * m.angle_increment;
    scene_.rays.push_back(
        {sensor.position(), toParent(sensor, Vec2(r * std::cos(a), r * std::sin(a)))});
  }
}

void SceneBuilder::onLines(const line_list_t& m) {
  ++scene_.messages;
  scene_.lines.clear();
  const bool robot = m.frame == line_list_t::FRAME_ROBOT;
  if (robot && !scene_.pose) return;
  for (const line_t& l : m.lines) {
    Vec2 a(l.x0, l.y0), b(l.x1, l.y1);
    if (robot) {
      a = toParent(*scene_.pose, a);
      b = toParent(*scene_.pose, b);
    }
    scene_.lines.push_back({a, b});
  }
}

void SceneBuilder::onMarbles(const marble_list_t& m, int source) {
  ++scene_.messages;
  std::vector<MarbleMark>& into = source == marble_t::SOURCE_LIDAR    ? scene_.lidar
                                  : source == marble_t::SOURCE_CAMERA ? scene_.camera
                                                                      : scene_.fused;
  into.clear();
  for (const marble_t& b : m.marbles) into.push_back({Vec2(b.x, b.y), b.radius, b.confidence});
}

void SceneBuilder::onMarbleEvent(const marble_event_t& m) {
  ++scene_.messages;
  scene_.marbles_total = m.total;
  if (m.collected) scene_.finds.push_back({m.id, Vec2(m.x, m.y), m.room, m.utime});
}

void SceneBuilder::onPath(const path_t& m) {
  ++scene_.messages;
  scene_.path.clear();
  for (const point2d_t& p : m.points) scene_.path.emplace_back(p.x, p.y);
  scene_.path_planner = m.planner;
}

void SceneBuilder::onGoal(const nav_goal_t& m) {
  ++scene_.messages;
  if (m.kind == nav_goal_t::KIND_NONE) {
    scene_.goal.reset();
  } else {
    scene_.goal = Goal{Vec2(m.x, m.y), m.kind, m.tolerance};
  }
}

void SceneBuilder::onPlan(const room_plan_t& m) {
  ++scene_.messages;
  scene_.plan = m.rooms;
  scene_.plan_policy = m.policy;
}

void SceneBuilder::onMission(const mission_status_t& m) {
  ++scene_.messages;
  scene_.mission = m;
}

void SceneBuilder::onSimStatus(const sim_status_t& m) {
  ++scene_.messages;
  scene_.marbles_total = m.marbles_total;
}

void SceneBuilder::onCamera(const image_t& m) {
  ++scene_.messages;
  scene_.camera_frame = m;
}

void SceneBuilder::onMap(const occupancy_grid_t& m) {
  ++scene_.messages;
  scene_.map = m;
}

std::string statusLine(const Scene& scene) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1)
      << (scene.sim_utime < 0 ? 0.0 : static_cast<double>(scene.sim_utime) * 1e-6) << " s";
  out << " | marbles " << scene.finds.size() << "/";
  if (scene.marbles_total >= 0) {
    out << scene.marbles_total;
  } else {
    out << "?";
  }
  if (scene.mission) {
    out << " | room " << scene.mission->current_room << " | " << scene.mission->state;
  } else {
    out << " | no mission";
  }
  return out.str();
}

}  // namespace marblebot::viewer
