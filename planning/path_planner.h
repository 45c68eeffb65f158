// The model-based planner's interface: a collision-free path on a known map for a disc
// robot, or the reason there is none. The mission codes against this header only; the
// implementation (brushfire clearance + A* on a clearance-weighted grid, or a roadmap on
// the brushfire skeleton, then line-of-sight smoothing) lives behind makePathPlanner.
//
// Pure C++ (no LCM). Coordinates are world metres (common/grid_map.h conventions).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/geometry.h"
#include "common/grid_map.h"

namespace marblebot::planning {

enum class PlanStatus {
  kOk,           // path found: points[0] = start, points.back() = goal
  kStartInWall,  // start cell is not free, or closer to a wall than the robot radius
                 // (after snapping: see PlannerConfig::snap_radius)
  kGoalInWall,   // goal cell is not free, or the robot does not fit there
  kUnreachable,  // start and goal are in different free components for this radius
  kOutsideMap,   // start or goal outside the map image
};
const char* planStatusName(PlanStatus status);

enum class PlannerKind {
  kAStar,    // A* on the 8-connected grid, cost weighted by inverse clearance
  kRoadmap,  // shortest path on the brushfire skeleton (generalised Voronoi graph)
};
const char* plannerKindName(PlannerKind kind);

struct PlannerConfig {
  PlannerKind kind = PlannerKind::kAStar;
  double robot_radius = 0.35;  // m; cells with less clearance are forbidden
  // Tried first when above robot_radius: a path on the cells with this much clearance,
  // else (the goal reachable only through a narrower gap) one with robot_radius. The
  // fuzzy controller turns away from anything within about 0.42 m, so a gap of 0.8 m
  // between two posts, open to a 0.35 m radius, held it for good (cluttered seed 102).
  double preferred_radius = 0.45;  // m
  // Preferred clearance: cells closer than this to a wall cost extra (A*), and smoothing
  // keeps every shortcut at least this far from walls where the original path was.
  double comfort_clearance = 1.0;  // m
  double clearance_weight = 2.0;   // A*: cost factor 1 + w·(comfort − c)/comfort below comfort
  // A start/goal closer to a wall than robot_radius (but free) is moved to the nearest
  // cell with enough clearance within this distance; beyond it the status is *InWall.
  double snap_radius = 0.6;  // m
  bool smooth = true;        // line-of-sight shortcutting
};

struct Path {
  PlanStatus status = PlanStatus::kUnreachable;
  std::string reason;          // one line for logs when status != kOk (names the point)
  std::vector<Vec2> points;    // world m, start first, goal last; empty unless kOk
  double length = 0.0;         // m, sum of segment lengths
  double min_clearance = 0.0;  // m, smallest wall clearance along the polyline (sampled)

  bool ok() const { return status == PlanStatus::kOk; }
};

class PathPlanner {
 public:
  virtual ~PathPlanner() = default;
  // Plans from start to goal. Never throws on bad points: the status says why.
  virtual Path plan(const Vec2& start, const Vec2& goal) const = 0;
  // Wall clearance (m) at a world point from the brushfire map; 0 in walls / outside.
  virtual double clearance(const Vec2& world) const = 0;
  const PlannerConfig& config() const { return config_; }

 protected:
  explicit PathPlanner(PlannerConfig config) : config_(config) {}
  PlannerConfig config_;
};

// Builds the distance map once (one distance transform of the map); plan() is then const
// and keeps no state between calls, so one planner may serve many queries.
std::unique_ptr<PathPlanner> makePathPlanner(const GridMap& map, const PlannerConfig& config);

// Sum of segment lengths (m).
double polylineLength(const std::vector<Vec2>& points);

// ---- Following a path: what the mission needs to stream waypoint GOALs and replan ----

// Where a point lies relative to a polyline.
struct PathProjection {
  std::size_t segment = 0;  // index i of the segment points[i] -> points[i+1]
  Vec2 closest;             // nearest point on the path
  double distance = 0.0;    // m, from the query point to the path (off-path distance)
  double progress = 0.0;    // m along the path from points[0] to `closest`
  double remaining = 0.0;   // m along the path from `closest` to the goal
};
// Nearest point of the path to `p` (a one-point path projects onto that point).
PathProjection projectOntoPath(const std::vector<Vec2>& path, const Vec2& p);

// The point `lookahead` metres along the path beyond the projection of `p`
// (the goal when fewer remain). The carrot a waypoint GOAL stream follows.
Vec2 lookaheadPoint(const std::vector<Vec2>& path, const Vec2& p, double lookahead);

// Follows one path: stepped per tick with the robot position, it returns the next
// waypoint to publish as a GOAL and tracks progress. Never moves backwards along the path
// (progress is monotone), so a robot that swings wide still heads on.
class PathFollower {
 public:
  struct Config {
    double lookahead = 2.0;       // m along the path ahead of the robot
    double off_path_limit = 1.5;  // m; farther from the path ⇒ offPath() (replan)
    double goal_tolerance = 0.3;  // m; the final GOAL's tolerance
    double pass_tolerance = 1.0;  // m; intermediate waypoint GOALs' tolerance
    // With a clearance map (the constructor's `clearance`): the carrot is pulled back
    // along the path until the straight line from the robot to it keeps this far from
    // walls (or as far as the path itself does over that stretch, if less). The
    // controller heads straight for the carrot, so a carrot 2.5 m on round a post or a
    // desk corner would send it into the post, where avoidance and goal seeking deadlock.
    double sight_clearance = 0.5;    // m
    double sighted_tolerance = 0.2;  // m; the GOAL tolerance of a pulled-back carrot
  };
  // Wall clearance (m) at a world point; 0 in walls.
  using Clearance = std::function<double(const Vec2&)>;
  struct Step {
    Vec2 waypoint;           // publish this as the GOAL position
    double tolerance = 0.0;  // and this as its tolerance
    bool final = false;      // waypoint is the path's goal
    double progress = 0.0;   // m along the path
    double remaining = 0.0;  // m to the goal along the path
    double off_path = 0.0;   // m from the path
    bool sighted = false;    // the carrot was pulled back to keep the line to it clear
  };

  PathFollower(std::vector<Vec2> path, Config config, Clearance clearance = {});
  Step step(const Vec2& robot);
  bool offPath() const { return off_path_; }
  const std::vector<Vec2>& path() const { return path_; }

 private:
  // The carrot (m along the path) pulled back until the line from `robot` to it is clear.
  double sightedCarrot(const Vec2& robot, double carrot) const;
  // Least clearance along the segment a-b, sampled at the map's scale.
  double lineClearance(const Vec2& a, const Vec2& b) const;

  std::vector<Vec2> path_;
  Config config_;
  Clearance clearance_;
  double progress_ = 0.0;
  bool off_path_ = false;
};

}  // namespace marblebot::planning
