// What the viewer knows about a run: the newest message of each kind and the history a
// summary needs (trail, finds with their times, rooms searched in order). Messages in,
// plain values out; no LCM and no drawing here (tools/viewer/draw.h draws a Scene).
#pragma once

#include <cstdint>
#include <marblebot/image_t.hpp>
#include <marblebot/laser_scan_t.hpp>
#include <marblebot/line_list_t.hpp>
#include <marblebot/marble_event_t.hpp>
#include <marblebot/marble_list_t.hpp>
#include <marblebot/mission_status_t.hpp>
#include <marblebot/nav_goal_t.hpp>
#include <marblebot/occupancy_grid_t.hpp>
#include <marblebot/path_t.hpp>
#include <marblebot/pose2d_t.hpp>
#include <marblebot/room_plan_t.hpp>
#include <marblebot/sim_status_t.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/geometry.h"

namespace marblebot::viewer {

struct Segment {
  Vec2 a, b;
};

struct MarbleMark {
  Vec2 position;
  double radius = 0.0;
  double confidence = 0.0;
};

struct Find {
  int id = -1;
  Vec2 position;
  int room = 0;
  std::int64_t utime = 0;  // simulation time of the collection
};

struct Goal {
  Vec2 position;
  int kind = 0;
  double tolerance = 0.0;
};

struct Scene {
  std::int64_t sim_utime = -1;  // newest simulation time seen (POSE_TRUTH)
  std::int64_t first_utime = -1;
  std::optional<Pose2D> pose;
  std::vector<Vec2> trail;     // POSE_TRUTH, one point per kTrailStep metres
  std::vector<Segment> rays;   // the newest SCAN's finite beams, world frame
  std::vector<Segment> lines;  // the newest LINES, world frame
  std::vector<MarbleMark> lidar, camera, fused;
  std::vector<Find> finds;
  int marbles_total = -1;
  std::vector<Vec2> path;
  std::string path_planner;
  std::optional<Goal> goal;
  std::vector<int> plan;
  std::string plan_policy;
  std::optional<mission_status_t> mission;
  std::optional<image_t> camera_frame;
  std::optional<occupancy_grid_t> map;
  long long messages = 0;
};

inline constexpr double kTrailStep = 0.05;  // m between trail points

// Folds one message into the scene. Robot-frame data (SCAN, LINES in FRAME_ROBOT) are put
// in the world frame with the newest pose.
class SceneBuilder {
 public:
  const Scene& scene() const { return scene_; }
  void onPose(const pose2d_t& m);
  void onScan(const laser_scan_t& m);
  void onLines(const line_list_t& m);
  void onMarbles(const marble_list_t& m, int source);  // marble_t::SOURCE_*
  void onMarbleEvent(const marble_event_t& m);
  void onPath(const path_t& m);
  void onGoal(const nav_goal_t& m);
  void onPlan(const room_plan_t& m);
  void onMission(const mission_status_t& m);
  void onSimStatus(const sim_status_t& m);
  void onCamera(const image_t& m);
  void onMap(const occupancy_grid_t& m);

 private:
  Scene scene_;
};

// "12.3 s | marbles 1/2 | room 2 | searching": the status line.
std::string statusLine(const Scene& scene);

}  // namespace marblebot::viewer
