// marblebot-planners-experiment: the seed's test A.4 reproduced. Each planner drives the
// simulated robot from the world's start to an interior point of every room, in lockstep
// and in one process: each tick the real simulator (marblebot_sim) gives the scan and the
// true pose, the planner gives the GOAL, the real fuzzy controller (control::ControlLoop
// with control/obstacle_goal.fll) answers the scan with a DRIVE, applied before the next
// tick. Reports success, distance driven, time, closest approach of the robot centre to a
// wall, and driven (and planned) length over the oracle's shortest path; table on stdout,
// --csv, --png.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/clearance.h"
#include "common/cli.h"
#include "common/input_error.h"
#include "common/log.h"
#include "common/progress.h"
#include "common/wall_distance.h"
#include "common/world.h"
#include "common/world_picture.h"
#include "control/control_config.h"
#include "control/control_loop.h"
#include "planning/oracle.h"
#include "planning/path_planner.h"
#include "planning/tangent_bug.h"
#include "sim/config.h"
#include "sim/lidar.h"
#include "sim/simulator.h"

namespace mb = marblebot;
namespace ctl = marblebot::control;
namespace pl = marblebot::planning;

namespace {

constexpr const char* kName = "marblebot-planners-experiment";

struct Target {
  int label = 0;
  mb::Vec2 point;
  double oracle = 0.0;  // m, shortest path from the start (Lazy Theta*)
};

struct Run {
  std::string planner;
  const Target* target = nullptr;
  bool reached = false;
  std::string why;  // when not reached
  std::int64_t collisions = 0;
  double time = 0.0;      // s of simulation time
  double distance = 0.0;  // m driven by the robot centre
  double closest = 1e9;   // m, robot centre to the nearest wall
  double planned = 0.0;   // m, the model-based planner's path (0 for the bug)
  double plan_ms = 0.0;   // wall time of planning (model-based)
  std::vector<mb::Vec2> trajectory;
  std::vector<mb::Vec2> path;
  double ratio() const { return target->oracle > 0 ? distance / target->oracle : 0.0; }
};

std::string fixed(double v, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << v;
  return out.str();
}

// An interior point per room: its centroid, moved to the nearest cell of the same room
// with at least `clearance` to the walls (the centroid of an L-shaped room may be a wall).
std::vector<Target> roomTargets(const mb::World& world, double clearance) {
  const cv::Mat c = mb::clearanceMetres(world.grid);
  std::vector<Target> out;
  for (const mb::Room& room : world.roomSummary()) {
    double best = 1e18;
    double best_clear = -1.0;
    mb::Vec2 chosen = room.centroid;
    mb::Vec2 fallback = room.centroid;
    for (int r = 0; r < world.grid.height(); ++r) {
      for (int col = 0; col < world.grid.width(); ++col) {
        const mb::Vec2 p = world.grid.pixelCentre({col, r});
        if (world.roomAt(p) != room.label) continue;
        const double cl = c.at<float>(r, col);
        if (cl > best_clear) {
          best_clear = cl;
          fallback = p;
        }
        const double d = (p - room.centroid).squaredNorm();
        if (cl >= clearance && d < best) {
          best = d;
          chosen = p;
        }
      }
    }
    out.push_back({room.label, best < 1e18 ? chosen : fallback, 0.0});
  }
  return out;
}

// Without room labels (a bare floor plan): the most open points, greedily, each at least
// `spacing` from the others (a stand-in for room interiors; labelled 1..n by openness).
std::vector<Target> openPoints(const mb::World& world, int count, double spacing) {
  const cv::Mat c = mb::clearanceMetres(world.grid);
  std::vector<std::pair<float, mb::Pixel>> cells;
  for (int r = 0; r < c.rows; ++r) {
    for (int col = 0; col < c.cols; ++col) {
      if (c.at<float>(r, col) >= 1.0f) cells.push_back({c.at<float>(r, col), {col, r}});
    }
  }
  std::stable_sort(cells.begin(), cells.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<Target> out;
  for (const auto& [clear, px] : cells) {
    if (static_cast<int>(out.size()) >= count) break;
    const mb::Vec2 p = world.grid.pixelCentre(px);
    bool far = true;
    for (const Target& t : out) far &= (t.point - p).norm() >= spacing;
    if (far) out.push_back({static_cast<int>(out.size()) + 1, p, 0.0});
  }
  return out;
}

struct Options {
  double tolerance = 0.3;   // m, the final goal
  double time_base = 30.0;  // s, limit = base + factor · oracle / max speed
  double time_factor = 4.0;
  pl::PathFollower::Config follow;
  bool trace = false;  // one stderr line per scan (tangent bug)
};

// Drives one run: `goal_for` gives the GOAL each lidar tick (and says when to give up).
template <typename GoalFn>
void drive(const mb::World& world, const mb::sim::SimConfig& sim_config,
           ctl::FuzzyController& controller, const ctl::LoopConfig& loop_config,
           const mb::WallDistance& walls, const Options& options, double max_speed, Run& run,
           GoalFn goal_for) {
  mb::sim::Simulator sim(world, sim_config, 1);
  sim.resetWithMarbles({});
  ctl::ControlLoop loop(controller, loop_config);
  const double limit = options.time_base + options.time_factor * run.target->oracle / max_speed;
  const int steps_per_tick = sim_config.stepsPerTick();
  const int lidar_every = sim_config.lidarEveryTicks();
  std::vector<float> ranges;
  mb::Pose2D last = sim.truePose();
  run.trajectory.push_back(last.position());
  std::optional<ctl::Goal> goal;
  for (std::int64_t tick = 0; sim.simTime() < limit; ++tick) {
    const std::int64_t utime = sim.utime();
    const mb::Pose2D pose = sim.truePose();
    const auto twist = sim.trueTwist();
    loop.onPose({utime, pose, twist.linear, twist.angular});
    if (tick % lidar_every == 0) {
      sim.scan(&ranges);
      ctl::Scan scan = mb::sim::makeLaserScan(sim_config.lidar, ranges);
      scan.utime = utime;
      scan.tick = tick;
      bool final = false;
      std::string stop;
      goal = goal_for(scan, pose, utime, &final, &stop);
      if (!stop.empty()) {
        run.why = stop;
        break;
      }
      if (goal) loop.onGoal(*goal);
      const ctl::DriveOutput out = loop.onScan(scan);
      if (out.mode == ctl::Mode::kArrived && final) {
        run.reached = true;
        break;
      }
      sim.command({out.drive.linear, out.drive.angular});
    }
    for (int s = 0; s < steps_per_tick; ++s) {
      sim.step();
      const mb::Pose2D now = sim.truePose();
      run.distance += std::hypot(now.x - last.x, now.y - last.y);
      run.closest = std::min(run.closest, walls.at(now.position()));
      last = now;
    }
    run.trajectory.push_back(last.position());
  }
  if (!run.reached && run.why.empty()) run.why = "time limit";
  run.time = sim.simTime();
  run.collisions = sim.wallCollisions();
}

Run runModel(const mb::World& world, const mb::sim::SimConfig& sim_config,
             ctl::FuzzyController& controller, const ctl::LoopConfig& loop_config,
             const mb::WallDistance& walls, const Options& options, const pl::PathPlanner& planner,
             const Target& target) {
  Run run;
  run.planner = pl::plannerKindName(planner.config().kind);
  run.target = &target;
  const auto t0 = std::chrono::steady_clock::now();
  const pl::Path path = planner.plan(world.robot_start.position(), target.point);
  run.plan_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (!path.ok()) {
    run.why = path.reason;
    run.trajectory.push_back(world.robot_start.position());
    return run;
  }
  run.planned = path.length;
  run.path = path.points;
  pl::PathFollower::Config follow = options.follow;
  follow.goal_tolerance = options.tolerance;
  pl::PathFollower follower(path.points, follow);
  drive(
      world, sim_config, controller, loop_config, walls, options,
      controller.config().limits.max_linear, run,
      [&](const ctl::Scan&, const mb::Pose2D& pose, std::int64_t utime, bool* final, std::string*) {
        const auto step = follower.step(pose.position());
        *final = step.final;
        return ctl::Goal{utime, ctl::GoalKind::kWaypoint, step.waypoint, step.tolerance};
      });
  return run;
}

Run runBug(const mb::World& world, const mb::sim::SimConfig& sim_config,
           ctl::FuzzyController& controller, const ctl::LoopConfig& loop_config,
           const mb::WallDistance& walls, const Options& options, pl::TangentBugConfig config,
           const Target& target) {
  Run run;
  run.planner = std::string("bug-") + pl::bugVariantName(config.variant);
  run.target = &target;
  config.goal_tolerance = options.tolerance;
  pl::TangentBug bug(config, target.point);
  drive(world, sim_config, controller, loop_config, walls, options,
        controller.config().limits.max_linear, run,
        [&](const ctl::Scan& scan, const mb::Pose2D& pose, std::int64_t utime, bool* final,
            std::string* stop) {
          const pl::BugStep step = bug.step(scan, pose);
          if (options.trace) {
            std::fprintf(stderr, "t=%.1f pose=(%.2f,%.2f,%.2f) %s -> (%.2f,%.2f)\n",
                         static_cast<double>(utime) * 1e-6, pose.x, pose.y, pose.theta,
                         pl::bugModeName(step.mode), step.waypoint.x(), step.waypoint.y());
          }
          if (step.mode == pl::BugMode::kUnreachable) *stop = "tangent bug: loop, unreachable";
          *final = step.final;
          return ctl::Goal{utime, ctl::GoalKind::kWaypoint, step.waypoint, step.tolerance};
        });
  return run;
}

struct Summary {
  int runs = 0;
  int reached = 0;
  std::int64_t collisions = 0;
  double distance = 0.0;
  double time = 0.0;
  double closest = 1e9;
  double ratio_sum = 0.0;
  double ratio_max = 0.0;
  double planned_ratio_max = 0.0;
  double plan_ms_max = 0.0;
  void add(const Run& r) {
    ++runs;
    collisions += r.collisions;
    closest = std::min(closest, r.closest);
    plan_ms_max = std::max(plan_ms_max, r.plan_ms);
    if (!r.reached) return;
    ++reached;
    distance += r.distance;
    time += r.time;
    ratio_sum += r.ratio();
    ratio_max = std::max(ratio_max, r.ratio());
    if (r.planned > 0)
      planned_ratio_max = std::max(planned_ratio_max, r.planned / r.target->oracle);
  }
};

void printRuns(const std::vector<Run>& runs) {
  std::cout << "| planner | room | goal (x, y) | reached | collisions | time (s) | distance (m) "
               "| oracle (m) | distance / oracle | planned / oracle | closest (m) | plan (ms) |\n"
               "|---|---:|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Run& r : runs) {
    std::cout << "| " << r.planner << " | " << r.target->label << " | ("
              << fixed(r.target->point.x(), 1) << ", " << fixed(r.target->point.y(), 1) << ") | "
              << (r.reached ? "yes" : "no: " + r.why) << " | " << r.collisions << " | "
              << fixed(r.time, 1) << " | " << fixed(r.distance, 1) << " | "
              << fixed(r.target->oracle, 1) << " | " << fixed(r.ratio(), 3) << " | "
              << (r.planned > 0 ? fixed(r.planned / r.target->oracle, 3) : "-") << " | "
              << fixed(r.closest, 3) << " | " << (r.planned > 0 ? fixed(r.plan_ms, 1) : "-")
              << " |\n";
  }
}

void printSummary(const std::map<std::string, Summary>& by_planner) {
  std::cout
      << "\n| planner | reached | collisions | mean distance (m) | mean time (s) | distance / "
         "oracle (mean / max) | planned / oracle (max) | closest approach (m) | plan time "
         "max (ms) |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& [name, s] : by_planner) {
    const int n = std::max(1, s.reached);
    std::cout << "| " << name << " | " << s.reached << "/" << s.runs << " | " << s.collisions
              << " | " << fixed(s.distance / n, 1) << " | " << fixed(s.time / n, 1) << " | "
              << fixed(s.ratio_sum / n, 3) << " / " << fixed(s.ratio_max, 3) << " | "
              << (s.planned_ratio_max > 0 ? fixed(s.planned_ratio_max, 3) : "-") << " | "
              << fixed(s.closest, 3) << " | "
              << (s.planned_ratio_max > 0 ? fixed(s.plan_ms_max, 1) : "-") << " |\n";
  }
}

void writeCsv(const std::string& path, const std::vector<Run>& runs) {
  std::ofstream out(path);
  if (!out) throw mb::InputError(path, "", "cannot write the CSV");
  out << "planner,room,goal_x,goal_y,reached,why,collisions,time_s,distance_m,oracle_m,"
         "distance_over_oracle,planned_m,planned_over_oracle,closest_m,plan_ms\n";
  for (const Run& r : runs) {
    out << r.planner << ',' << r.target->label << ',' << fixed(r.target->point.x(), 3) << ','
        << fixed(r.target->point.y(), 3) << ',' << (r.reached ? 1 : 0) << ",\"" << r.why << "\","
        << r.collisions << ',' << fixed(r.time, 2) << ',' << fixed(r.distance, 3) << ','
        << fixed(r.target->oracle, 3) << ',' << fixed(r.ratio(), 4) << ',' << fixed(r.planned, 3)
        << ',' << fixed(r.planned > 0 ? r.planned / r.target->oracle : 0.0, 4) << ','
        << fixed(r.closest, 3) << ',' << fixed(r.plan_ms, 2) << '\n';
  }
}

void writePicture(const std::string& path, const mb::World& world, const std::vector<Run>& runs,
                  const std::vector<std::vector<mb::Vec2>>& oracle_paths) {
  cv::Mat picture = mb::drawWorld(world, 1700);
  // Lighten the room colours so the paths stand out.
  picture = picture * 0.5 + cv::Scalar(127, 127, 127);
  const auto poly = [&](const std::vector<mb::Vec2>& pts, cv::Scalar colour, int width) {
    for (std::size_t i = 1; i < pts.size(); ++i) {
      cv::line(picture, mb::pictureAt(world, picture, pts[i - 1]),
               mb::pictureAt(world, picture, pts[i]), colour, width, cv::LINE_AA);
    }
  };
  for (const auto& p : oracle_paths) poly(p, {0, 0, 0}, 1);
  const std::map<std::string, cv::Scalar> colours = {{"astar", {200, 80, 0}},
                                                     {"roadmap", {0, 150, 0}},
                                                     {"bug-classic", {160, 0, 160}},
                                                     {"bug-greedy", {0, 140, 220}}};
  for (const Run& r : runs) {
    const auto it = colours.find(r.planner);
    const cv::Scalar colour = it == colours.end() ? cv::Scalar(80, 80, 80) : it->second;
    poly(r.trajectory, r.reached ? colour : cv::Scalar(0, 0, 255), 2);
    cv::drawMarker(picture, mb::pictureAt(world, picture, r.target->point), {0, 0, 0},
                   cv::MARKER_CROSS, 12, 2);
  }
  int y = picture.rows - 12;
  std::string legend = "thin black: oracle; red: failed;";
  for (const auto& [name, c] : colours) {
    bool used = false;
    for (const Run& r : runs) used |= r.planner == name;
    if (used) legend += " " + name;
  }
  cv::putText(picture, legend + " (blue astar, green roadmap, purple bug-classic, orange greedy)",
              {10, y}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {0, 0, 0}, 1, cv::LINE_AA);
  if (!cv::imwrite(path, picture)) throw mb::InputError(path, "", "cannot write the PNG");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "marblebot-planners-experiment: the seed's test A.4: each planner drives the simulated\n"
      "robot from the start to every room, in lockstep in one process (marblebot_sim +\n"
      "marblebot_control + marblebot_planning). Table on stdout, --csv, --png."};
  std::string world_path = "worlds/bigworld.yaml";
  std::string sim_config_path;
  std::string control_config_path;
  std::string csv_path;
  std::string png_path;
  std::string planners = "astar,roadmap,bug-classic,bug-greedy";
  double oracle_radius = 0.3;
  double robot_radius = 0.55;
  double comfort = 1.2;
  double room_clearance = 1.0;
  int only_room = 0;
  int open_points = 14;
  double open_spacing = 8.0;
  Options options;
  app.add_option("--world", world_path, "world YAML or floor-plan image (default bigworld)");
  app.add_option("--sim-config", sim_config_path, "simulator YAML");
  app.add_option("--config", control_config_path, "controller YAML");
  app.add_option("--planners", planners, "comma list of astar, roadmap, bug-classic, bug-greedy");
  app.add_option("--oracle-radius", oracle_radius, "robot radius for the oracle (default 0.3 m)");
  app.add_option("--robot-radius", robot_radius,
                 "planner: least clearance of the path (default 0.55 m)");
  app.add_option("--comfort", comfort, "planner: preferred clearance (default 1.2 m)");
  app.add_option("--lookahead", options.follow.lookahead, "path follower carrot (default 2 m)");
  app.add_option("--room-clearance", room_clearance,
                 "room goal: least clearance to the walls (default 1 m)");
  app.add_option("--room", only_room, "only this room label");
  app.add_option("--open-points", open_points,
                 "world without room labels: this many most open points as goals (default 14)");
  app.add_option("--open-spacing", open_spacing, "... at least this far apart (default 8 m)");
  app.add_flag("--trace", options.trace, "tangent bug: one line per scan on stderr");
  app.add_option("--csv", csv_path, "one row per run");
  app.add_option("--png", png_path, "all paths over the map");
  return mb::runMain(kName, app, argc, argv, [&] {
    const mb::World world = mb::loadWorld(world_path);

    mb::sim::SimConfig sim_config =
        sim_config_path.empty() ? mb::sim::SimConfig{} : mb::sim::loadSimConfig(sim_config_path);
    sim_config.camera_enabled = false;
    const ctl::ControlConfig control = control_config_path.empty()
                                           ? ctl::defaultControlConfig()
                                           : ctl::loadControlConfig(control_config_path);
    ctl::FuzzyController controller(control.controller);
    const mb::WallDistance walls(world.grid);

    std::vector<Target> targets = world.rooms.empty() ? openPoints(world, open_points, open_spacing)
                                                      : roomTargets(world, room_clearance);
    if (world.rooms.empty()) {
      mb::logInfo(world.name, ": no room labels; ", targets.size(),
                  " most open points as goals (--open-points)");
    }
    if (only_room > 0) {
      std::erase_if(targets, [&](const Target& t) { return t.label != only_room; });
    }
    const pl::Oracle oracle(world.grid, {oracle_radius, 2, 0.5});
    std::vector<mb::Vec2> points;
    for (const auto& t : targets) points.push_back(t.point);
    const auto t0 = std::chrono::steady_clock::now();
    const auto lengths = oracle.lengthsFrom(world.robot_start.position(), points);
    mb::logInfo(
        world.name, ": oracle lengths to ", targets.size(), " rooms in ",
        fixed(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2),
        " s");
    std::vector<std::vector<mb::Vec2>> oracle_paths;
    for (std::size_t i = 0; i < targets.size(); ++i) {
      if (!lengths[i]) {
        throw mb::InputError(world_path, "rooms",
                             "goal " + std::to_string(targets[i].label) +
                                 " is unreachable from the start for the oracle");
      }
      targets[i].oracle = *lengths[i];
      if (!png_path.empty()) {
        oracle_paths.push_back(oracle.path(world.robot_start.position(), targets[i].point));
      }
    }

    std::vector<Run> runs;
    std::map<std::string, Summary> by_planner;
    const long planner_count = 1 + std::count(planners.begin(), planners.end(), ',');
    mb::Progress progress = mb::Progress::onStderr(
        "planners-experiment", planner_count * static_cast<long>(targets.size()), "runs");
    std::stringstream list(planners);
    for (std::string name; std::getline(list, name, ',');) {
      std::unique_ptr<pl::PathPlanner> planner;
      if (name == "astar" || name == "roadmap") {
        pl::PlannerConfig pc;
        pc.kind = name == "astar" ? pl::PlannerKind::kAStar : pl::PlannerKind::kRoadmap;
        pc.robot_radius = robot_radius;
        pc.comfort_clearance = comfort;
        planner = pl::makePathPlanner(world.grid, pc);
      } else if (name != "bug-classic" && name != "bug-greedy") {
        throw mb::InputError("--planners", name, "unknown planner");
      }
      for (const Target& t : targets) {
        if (planner) {
          runs.push_back(
              runModel(world, sim_config, controller, control.loop, walls, options, *planner, t));
        } else {
          pl::TangentBugConfig bc;
          bc.variant = name == "bug-greedy" ? pl::BugVariant::kGreedy : pl::BugVariant::kClassic;
          runs.push_back(
              runBug(world, sim_config, controller, control.loop, walls, options, bc, t));
        }
        by_planner[name].add(runs.back());
        const Run& r = runs.back();
        progress.step(1, name + " room " + std::to_string(t.label) + ": " +
                             (r.reached ? "reached" : "NOT reached: " + r.why) + ", " +
                             fixed(r.distance, 1) + " m / oracle " + fixed(t.oracle, 1) +
                             " m, closest " + fixed(r.closest, 2) + " m");
      }
    }
    progress.finish();
    printRuns(runs);
    printSummary(by_planner);
    if (!csv_path.empty()) writeCsv(csv_path, runs);
    if (!png_path.empty()) writePicture(png_path, world, runs, oracle_paths);
    return mb::kExitOk;
  });
}
