// makePathPlanner: the A* planner on the brushfire map (astar.h), with the start/goal
// checks the mission relies on, then shortcutting (smoothing.h).
#include "planning/path_planner.h"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "planning/astar.h"
#include "planning/brushfire.h"
#include "planning/roadmap.h"
#include "planning/smoothing.h"

namespace marblebot::planning {

const char* planStatusName(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk:
      return "ok";
    case PlanStatus::kStartInWall:
      return "start in wall";
    case PlanStatus::kGoalInWall:
      return "goal in wall";
    case PlanStatus::kUnreachable:
      return "unreachable";
    case PlanStatus::kOutsideMap:
      return "outside map";
  }
  return "?";
}

const char* plannerKindName(PlannerKind kind) {
  return kind == PlannerKind::kAStar ? "astar" : "roadmap";
}

double polylineLength(const std::vector<Vec2>& points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

namespace {

std::string describe(const char* what, const Vec2& p) {
  std::ostringstream out;
  out.precision(2);
  out << std::fixed << what << " (" << p.x() << ", " << p.y() << ")";
  return out.str();
}

class GridPlanner final : public PathPlanner {
 public:
  GridPlanner(const GridMap& map, const PlannerConfig& config)
      : PathPlanner(config), brushfire_(map) {
    // Free components for this radius: different labels ⇒ unreachable, without a search.
    cv::Mat allowed = brushfire_.clearance() >= config.robot_radius;
    cv::connectedComponents(allowed, components_, 8, CV_32S);
    if (config.kind == PlannerKind::kRoadmap) {
      roadmap_ = std::make_unique<Roadmap>(brushfire_, config.robot_radius);
    }
  }

  double clearance(const Vec2& world) const override { return brushfire_.at(world); }

  Path plan(const Vec2& start, const Vec2& goal) const override {
    Path path;
    const GridMap& map = brushfire_.map();
    if (!map.contains(map.worldToPixel(start)) || !map.contains(map.worldToPixel(goal))) {
      return fail(PlanStatus::kOutsideMap,
                  describe(map.contains(map.worldToPixel(start)) ? "goal" : "start",
                           map.contains(map.worldToPixel(start)) ? goal : start) +
                      " is outside the map");
    }
    if (map.at(goal) != Cell::kFree) {
      return fail(PlanStatus::kGoalInWall, describe("goal", goal) + " is inside a wall");
    }
    const auto s = snap(start);
    if (!s) {
      return fail(PlanStatus::kStartInWall,
                  describe("start", start) + " is closer to a wall than the robot radius");
    }
    // The goal snaps only to cells the start can reach: a goal beside a doorway the robot
    // does not fit through must not jump to the far side.
    const auto g = snap(goal, components_.at<int>(s->row, s->col));
    if (!g) {
      return fail(PlanStatus::kGoalInWall,
                  describe("goal", goal) + " is closer to a wall than the robot radius");
    }
    if (components_.at<int>(s->row, s->col) != components_.at<int>(g->row, g->col)) {
      return fail(PlanStatus::kUnreachable,
                  describe("goal", goal) + " is unreachable from " + describe("start", start));
    }
    std::vector<Vec2> points{start};
    if (map.worldToPixel(start) != *s) points.push_back(map.pixelCentre(*s));
    const auto interior = search(*s, *g);
    if (!interior) {
      return fail(PlanStatus::kUnreachable, describe("goal", goal) + ": no path found");
    }
    points.insert(points.end(), interior->begin(), interior->end());
    points.push_back(map.worldToPixel(goal) == *g ? goal : map.pixelCentre(*g));
    if (config_.smooth) points = shortcutPath(brushfire_, points, config_.comfort_clearance);
    path.status = PlanStatus::kOk;
    path.points = std::move(points);
    path.length = polylineLength(path.points);
    path.min_clearance = brushfire_.pathClearance(path.points);
    return path;
  }

 private:
  static Path fail(PlanStatus status, std::string reason) {
    Path path;
    path.status = status;
    path.reason = std::move(reason);
    return path;
  }

  // The interior cells of the search from s to g (excluding both), as world points.
  std::optional<std::vector<Vec2>> search(Pixel s, Pixel g) const {
    std::vector<Vec2> out;
    if (s == g) return out;
    if (roadmap_) return roadmap_->route(s, g);
    const auto cells =
        gridAStar(brushfire_, s, g,
                  {config_.robot_radius, config_.comfort_clearance, config_.clearance_weight});
    if (cells.empty()) return std::nullopt;
    for (std::size_t i = 1; i + 1 < cells.size(); ++i) {
      out.push_back(brushfire_.map().pixelCentre(cells[i]));
    }
    return out;
  }

  // The cell of `p`, or the nearest one within snap_radius where the robot fits (in
  // free component `component` when given).
  std::optional<Pixel> snap(const Vec2& p, int component = -1) const {
    const GridMap& map = brushfire_.map();
    const Pixel c = map.worldToPixel(p);
    if (brushfire_.at(c) >= config_.robot_radius) return c;  // fits where it is
    const auto fits = [&](Pixel q) {
      return brushfire_.at(q) >= config_.robot_radius &&
             (component < 0 || components_.at<int>(q.row, q.col) == component);
    };
    const int reach = static_cast<int>(std::ceil(config_.snap_radius / map.resolution()));
    std::optional<Pixel> best;
    int best_d2 = reach * reach + 1;
    for (int dr = -reach; dr <= reach; ++dr) {
      for (int dc = -reach; dc <= reach; ++dc) {
        const Pixel q{c.col + dc, c.row + dr};
        const int d2 = dr * dr + dc * dc;
        if (d2 < best_d2 && fits(q)) {
          best = q;
          best_d2 = d2;
        }
      }
    }
    return best;
  }

  Brushfire brushfire_;
  cv::Mat components_;
  std::unique_ptr<Roadmap> roadmap_;
};

// The preferred radius first, then the robot radius (PlannerConfig::preferred_radius).
class PreferringPlanner final : public PathPlanner {
 public:
  PreferringPlanner(const GridMap& map, const PlannerConfig& config)
      : PathPlanner(config), wide_(map, widened(config)), narrow_(map, config) {}

  double clearance(const Vec2& world) const override { return narrow_.clearance(world); }

  Path plan(const Vec2& start, const Vec2& goal) const override {
    Path wide = wide_.plan(start, goal);
    return wide.ok() ? wide : narrow_.plan(start, goal);
  }

 private:
  static PlannerConfig widened(PlannerConfig config) {
    config.robot_radius = config.preferred_radius;
    return config;
  }
  GridPlanner wide_;
  GridPlanner narrow_;
};

}  // namespace

std::unique_ptr<PathPlanner> makePathPlanner(const GridMap& map, const PlannerConfig& config) {
  if (config.preferred_radius > config.robot_radius) {
    return std::make_unique<PreferringPlanner>(map, config);
  }
  return std::make_unique<GridPlanner>(map, config);
}

}  // namespace marblebot::planning
