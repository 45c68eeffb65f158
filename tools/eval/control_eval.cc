// marblebot-control-eval: the fuzzy controller driving the simulated robot on a world —
// random reachable goals inside rooms, doorway passages, corridor runs — in lockstep, in
// one process (the sim and control libraries together, as DESIGN.md allows for fast
// deterministic experiments): each tick the simulator's scan and true pose go through the
// same ControlLoop the node runs, and its DRIVE is applied before the next tick.
// A run succeeds when the robot centre comes within the tolerance of the goal (the
// simulator's truth, not the controller's own "arrived") before the time limit without
// a wall collision. Prints a table, writes a CSV (one row per run) and a PNG of the
// trajectories.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

#include "common/cli.h"
#include "common/input_error.h"
#include "common/log.h"
#include "common/progress.h"
#include "common/world.h"
#include "common/world_picture.h"
#include "control/control_config.h"
#include "control/control_loop.h"
#include "planning/segmentation.h"
#include "sim/config.h"
#include "sim/simulator.h"
#include "tools/eval/control_eval_judging.h"
#include "tools/eval/control_eval_scenarios.h"

namespace mb = marblebot;
namespace ctl = marblebot::control;

namespace {

constexpr const char* kName = "marblebot-control-eval";

// Room labels from the planner's segmentation (planning/segmentation.h), as a RoomMap.
mb::RoomMap segmentedRooms(const mb::GridMap& grid) {
  const marblebot::planning::Segmentation seg = marblebot::planning::segmentRooms(grid);
  if (seg.rooms > 255) throw std::runtime_error("segmentation: more than 255 rooms");
  std::vector<std::uint8_t> labels(static_cast<std::size_t>(grid.width()) * grid.height());
  for (int row = 0; row < grid.height(); ++row) {
    for (int col = 0; col < grid.width(); ++col) {
      labels[static_cast<std::size_t>(row) * grid.width() + col] =
          static_cast<std::uint8_t>(seg.labels.at<int>(row, col));
    }
  }
  return mb::RoomMap(grid.width(), grid.height(), std::move(labels));
}

struct RunResult {
  const ctl::EvalScenario* scenario = nullptr;
  // Judged by the simulator's truth, never by the controller's own "arrived": the robot
  // centre within the tolerance of the goal before the time limit.
  bool reached = false;
  bool claimed = false;  // the controller said "arrived" at some tick (for the record)
  std::int64_t collisions = 0;
  double time = 0.0;       // s of simulation time to the goal (or the limit)
  double path = 0.0;       // m driven by the robot centre
  double axle_path = 0.0;  // m driven by the drive axle's midpoint (turning in place: 0)
  double closest = 1e9;    // m, robot centre to the nearest wall, over every physics step
  double ratio = 0.0;      // path / (straight line − goal tolerance): the shortest drive
  std::vector<mb::Vec2> trajectory;
};

struct EvalOptions {
  bool trace = false;           // one stderr line per tick: pose, features, command
  double tolerance = 0.3;       // m, final goal
  double pass_tolerance = 1.0;  // m, intermediate corridor waypoints
  double time_base = 20.0;      // s, time limit = base + factor * straight / max speed
  double time_factor = 3.0;
};

ctl::Scan toScan(const mb::sim::LidarConfig& lidar, std::vector<float> ranges, std::int64_t utime,
                 std::int64_t tick) {
  ctl::Scan s = mb::sim::makeLaserScan(lidar, std::move(ranges));
  s.utime = utime;
  s.tick = tick;
  return s;
}

RunResult runScenario(const mb::World& world, const mb::sim::SimConfig& sim_config,
                      std::uint64_t seed, ctl::FuzzyController& controller,
                      const ctl::LoopConfig& loop_config, const mb::WallDistance& walls,
                      const ctl::EvalScenario& scenario, const EvalOptions& options) {
  mb::World placed = world;
  placed.robot_start = scenario.start;
  mb::sim::Simulator sim(placed, sim_config, seed);
  sim.resetWithMarbles({});
  ctl::ControlLoop loop(controller, loop_config);

  RunResult r;
  r.scenario = &scenario;
  const double limit = options.time_base + options.time_factor * scenario.straight /
                                               controller.config().limits.max_linear;
  const int steps_per_tick = sim_config.stepsPerTick();
  const int lidar_every = sim_config.lidarEveryTicks();
  std::size_t next = 0;
  std::vector<float> ranges;
  mb::Pose2D last = sim.truePose();
  const mb::Vec2 axle(sim_config.robot.wheel_x, 0.0);
  mb::Vec2 last_axle = mb::toParent(last, axle);
  r.trajectory.push_back(last.position());
  for (std::int64_t tick = 0; sim.simTime() < limit; ++tick) {
    const std::int64_t utime = sim.utime();
    const mb::Pose2D pose = sim.truePose();
    const auto twist = sim.trueTwist();
    // Corridor waypoints: the next one once this one is passed closely enough.
    const bool final_leg = next + 1 == scenario.waypoints.size();
    const double to_waypoint = (pose.position() - scenario.waypoints[next]).norm();
    if (final_leg &&
        ctl::reachedByTruth(pose.position(), scenario.waypoints[next], options.tolerance)) {
      r.reached = true;
      break;
    }
    loop.onPose({utime, pose, twist.linear, twist.angular});
    if (!final_leg && to_waypoint < options.pass_tolerance) ++next;
    ctl::Goal goal;
    goal.utime = utime;
    goal.kind = ctl::GoalKind::kWaypoint;
    goal.position = scenario.waypoints[next];
    goal.tolerance =
        next + 1 == scenario.waypoints.size() ? options.tolerance : options.pass_tolerance;
    loop.onGoal(goal);
    if (tick % lidar_every == 0) {
      sim.scan(&ranges);
      const ctl::DriveOutput out = loop.onScan(toScan(sim_config.lidar, ranges, utime, tick));
      if (options.trace && out.step) {
        const auto& f = out.step->scan;
        const auto& g = out.step->goal;
        std::fprintf(stderr,
                     "t=%.1f pose=(%.2f,%.2f,%.2f) obstacle=%.2f@%.2f front=%.2f left=%.2f "
                     "right=%.2f goal=%.2f@%.2f -> v=%.2f w=%.2f\n",
                     sim.simTime(), pose.x, pose.y, pose.theta, f.obstacle_distance,
                     f.obstacle_bearing, f.front, f.left_space, f.right_space, g.distance,
                     g.bearing, out.drive.linear, out.drive.angular);
      }
      if (out.mode == ctl::Mode::kArrived && next + 1 == scenario.waypoints.size()) {
        r.claimed = true;
      }
      sim.command({out.drive.linear, out.drive.angular});
    }
    for (int s = 0; s < steps_per_tick; ++s) {
      sim.step();
      const mb::Pose2D now = sim.truePose();
      r.path += std::hypot(now.x - last.x, now.y - last.y);
      const mb::Vec2 now_axle = mb::toParent(now, axle);
      r.axle_path += (now_axle - last_axle).norm();
      last_axle = now_axle;
      r.closest = std::min(r.closest, walls.at(now.position()));
      last = now;
    }
    r.trajectory.push_back(last.position());
  }
  r.time = sim.simTime();
  r.collisions = sim.wallCollisions();
  // The ratio uses the axle midpoint: a differential drive turning in place rotates about
  // it, so the chassis centre (wheel_x behind it) sweeps an arc that is no detour.
  r.ratio = r.axle_path / std::max(0.1, scenario.straight - options.tolerance);
  return r;
}

// A run succeeds when it reached the goal without touching a wall.
bool runSucceeded(const RunResult& r) { return ctl::runSucceeded(r.reached, r.collisions); }

struct Summary {
  int runs = 0;
  int succeeded = 0;
  int reached = 0;
  int collided = 0;  // runs with at least one wall collision (failed, reached or not)
  std::int64_t collisions = 0;
  double time_sum = 0.0;
  int los_runs = 0;
  double ratio_sum = 0.0;
  double ratio_max = 0.0;
  double closest_min = 1e9;
  double closest_sum = 0.0;

  void add(const RunResult& r) {
    ++runs;
    collisions += r.collisions;
    closest_min = std::min(closest_min, r.closest);
    closest_sum += r.closest;
    if (r.collisions > 0) ++collided;
    if (r.reached) ++reached;
    if (!runSucceeded(r)) return;
    ++succeeded;
    time_sum += r.time;
    if (r.scenario->line_of_sight) {
      const double ratio = r.ratio;
      ++los_runs;
      ratio_sum += ratio;
      ratio_max = std::max(ratio_max, ratio);
    }
  }
};

std::string fixed(double v, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << v;
  return out.str();
}

void printTable(const std::map<std::string, Summary>& by_kind, const Summary& all) {
  std::cout << "| scenarios | runs | succeeded (reached, no collision) | reached | runs with a "
               "collision | wall collisions | mean time (s) | path / straight, line of sight "
               "(mean / max, n) | closest approach to a wall (min / mean, m) |\n"
               "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  auto row = [](const std::string& name, const Summary& s) {
    std::cout << "| " << name << " | " << s.runs << " | " << s.succeeded << " ("
              << fixed(100.0 * s.succeeded / std::max(1, s.runs), 1) << " %) | " << s.reached
              << " | " << s.collided << " | " << s.collisions << " | "
              << fixed(s.succeeded ? s.time_sum / s.succeeded : 0.0, 1) << " | "
              << fixed(s.los_runs ? s.ratio_sum / s.los_runs : 0.0, 3) << " / "
              << fixed(s.ratio_max, 3) << ", " << s.los_runs << " | " << fixed(s.closest_min, 3)
              << " / " << fixed(s.runs ? s.closest_sum / s.runs : 0.0, 3) << " |\n";
  };
  for (const auto& [kind, s] : by_kind) row(kind, s);
  row("all", all);
}

void writeCsv(const std::string& path, const std::vector<RunResult>& results) {
  std::ofstream out(path);
  if (!out) throw mb::InputError(path, "", "cannot write the CSV");
  out << "kind,index,room_from,room_to,start_x,start_y,start_theta,goal_x,goal_y,waypoints,"
         "line_of_sight,straight_m,succeeded,reached,claimed_arrival,collisions,time_s,path_m,axle_"
         "path_m,path_ratio,closest_"
         "m\n";
  for (const auto& r : results) {
    const auto& s = *r.scenario;
    out << s.kind << ',' << s.index << ',' << s.room_from << ',' << s.room_to << ','
        << fixed(s.start.x, 3) << ',' << fixed(s.start.y, 3) << ',' << fixed(s.start.theta, 3)
        << ',' << fixed(s.waypoints.back().x(), 3) << ',' << fixed(s.waypoints.back().y(), 3) << ','
        << s.waypoints.size() << ',' << (s.line_of_sight ? 1 : 0) << ',' << fixed(s.straight, 3)
        << ',' << (runSucceeded(r) ? 1 : 0) << ',' << (r.reached ? 1 : 0) << ','
        << (r.claimed ? 1 : 0) << ',' << r.collisions << ',' << fixed(r.time, 2) << ','
        << fixed(r.path, 3) << ',' << fixed(r.axle_path, 3) << ',' << fixed(r.ratio, 3) << ','
        << fixed(r.closest, 3) << '\n';
  }
}

void writePicture(const std::string& path, const mb::World& world,
                  const std::vector<RunResult>& results) {
  cv::Mat picture = mb::drawWorld(world, 1700);
  const std::map<std::string, cv::Scalar> colours = {
      {"room", {200, 90, 0}}, {"doorway", {0, 140, 0}}, {"corridor", {160, 0, 160}}};
  for (const auto& r : results) {
    const cv::Scalar colour =
        runSucceeded(r) ? colours.at(r.scenario->kind) : cv::Scalar(0, 0, 255);
    for (std::size_t i = 1; i < r.trajectory.size(); ++i) {
      cv::line(picture, mb::pictureAt(world, picture, r.trajectory[i - 1]),
               mb::pictureAt(world, picture, r.trajectory[i]), colour, 2, cv::LINE_AA);
    }
    cv::circle(picture, mb::pictureAt(world, picture, r.scenario->start.position()), 3, colour, -1);
    cv::drawMarker(picture, mb::pictureAt(world, picture, r.scenario->waypoints.back()), colour,
                   cv::MARKER_CROSS, 9, 2);
  }
  cv::putText(picture,
              "blue: room goals, green: doorways, purple: corridor, red: failed or collided",
              {10, picture.rows - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {0, 0, 0}, 1, cv::LINE_AA);
  if (!cv::imwrite(path, picture)) throw mb::InputError(path, "", "cannot write the PNG");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "marblebot-control-eval: the fuzzy controller driving the simulated robot, in lockstep\n"
      "and in one process (marblebot_sim + marblebot_control): random reachable goals inside\n"
      "rooms, a passage each way through every doorway between two rooms, and corridor runs\n"
      "end to end (waypoints every 4 m). Reports success rate, wall collisions, time, path\n"
      "length against the straight line (goals in free line of sight) and the closest\n"
      "approach of the robot centre to a wall; table on stdout, --csv, --png, --json."};
  std::string world_path = "worlds/bigworld.yaml";
  std::string sim_config_path;
  std::string control_config_path;
  std::string csv_path;
  std::string png_path;
  int room_goals = 100;
  std::uint64_t seed = 1;
  int corridor_label = 1;
  bool doorways = true;
  bool json = false;
  std::string trace;
  app.add_option("--world", world_path, "world YAML (default worlds/bigworld.yaml)");
  app.add_option("--sim-config", sim_config_path, "simulator YAML (default: sim defaults)");
  app.add_option("--config", control_config_path, "controller YAML (control/control.yaml format)");
  app.add_option("--room-goals", room_goals, "random goals inside rooms (default 100)");
  app.add_option("--corridor", corridor_label,
                 "room label of the corridor, 0 for none (default 1)");
  app.add_flag("!--no-doorways", doorways, "skip the doorway passages");
  app.add_option("--seed", seed, "seed for scenarios and the simulator (default 1)");
  app.add_option("--csv", csv_path, "write one row per run here");
  app.add_option("--png", png_path, "write the trajectories here");
  app.add_option("--trace", trace,
                 "KIND:INDEX, e.g. room:58: run only that scenario, one line per tick");
  app.add_flag("--json", json, "print one JSON object per metric line instead of the table");
  return mb::runMain(kName, app, argc, argv, [&] {
    mb::World world = mb::loadWorld(world_path);
    // A map with no room labels (a SLAM map) is cut into rooms as the planner does, so that
    // room goals lie in one room and every doorway is a passage, as on the labelled worlds;
    // without it the whole map was one room and most goals lay behind walls.
    if (world.rooms.empty()) world.rooms = segmentedRooms(world.grid);
    mb::sim::SimConfig sim_config =
        sim_config_path.empty() ? mb::sim::SimConfig{} : mb::sim::loadSimConfig(sim_config_path);
    sim_config.camera_enabled = false;  // the controller does not look
    const ctl::ControlConfig control = control_config_path.empty()
                                           ? ctl::defaultControlConfig()
                                           : ctl::loadControlConfig(control_config_path);
    ctl::FuzzyController controller(control.controller);
    const mb::WallDistance walls(world.grid);

    std::vector<ctl::EvalScenario> scenarios =
        ctl::roomScenarios(world, walls, room_goals, seed, {}, corridor_label);
    if (doorways) {
      for (auto& s : ctl::doorwayScenarios(world, walls, seed)) scenarios.push_back(s);
    }
    if (corridor_label > 0) {
      for (auto& s : ctl::corridorScenarios(world, walls, corridor_label)) scenarios.push_back(s);
    }
    mb::logInfo(world.name, ": ", scenarios.size(), " runs");

    mb::Progress progress =
        mb::Progress::onStderr("control-eval", trace.empty() ? long(scenarios.size()) : 1L, "runs");
    std::vector<RunResult> results;
    std::map<std::string, Summary> by_kind;
    Summary all;
    for (const auto& s : scenarios) {
      EvalOptions options;
      if (!trace.empty()) {
        if (trace != s.kind + ":" + std::to_string(s.index)) continue;
        options.trace = true;
      }
      results.push_back(
          runScenario(world, sim_config, seed, controller, control.loop, walls, s, options));
      by_kind[s.kind].add(results.back());
      all.add(results.back());
      const RunResult& r = results.back();
      progress.step();
      if (!runSucceeded(r)) {
        progress.interrupt();  // the log line below, not in the middle of the bar
        mb::logInfo(s.kind, " ", s.index, ": ", r.reached ? "reached" : "NOT reached",
                    r.claimed && !r.reached ? " (the controller claimed arrival)" : "", ", ",
                    r.collisions, " collisions, from (", fixed(s.start.x, 2), ", ",
                    fixed(s.start.y, 2), ") to (", fixed(s.waypoints.back().x(), 2), ", ",
                    fixed(s.waypoints.back().y(), 2), ")");
      }
    }
    progress.finish();
    if (json) {
      auto metric = [](const std::string& name, double value, const std::string& unit) {
        std::cout << nlohmann::json{{"metric", name}, {"value", value}, {"unit", unit}}.dump()
                  << '\n';
      };
      metric("runs", all.runs, "count");
      metric("succeeded", 100.0 * all.succeeded / std::max(1, all.runs), "%");
      metric("reached", 100.0 * all.reached / std::max(1, all.runs), "%");
      metric("collided_runs", all.collided, "count");
      metric("wall_collisions", static_cast<double>(all.collisions), "count");
      metric("mean_time", all.succeeded ? all.time_sum / all.succeeded : 0.0, "s");
      metric("path_ratio_los_mean", all.los_runs ? all.ratio_sum / all.los_runs : 0.0, "ratio");
      metric("path_ratio_los_max", all.ratio_max, "ratio");
      metric("closest_approach_min", all.closest_min, "m");
    } else {
      printTable(by_kind, all);
      const double rate = 100.0 * all.succeeded / std::max(1, all.runs);
      std::cout << "\ntargets: succeeded (reached without a collision) >= 98 %: "
                << (rate >= 98.0 ? "met" : "NOT met")
                << "; 0 collisions: " << (all.collisions == 0 ? "met" : "NOT met")
                << "; path <= 1.2 x straight (line of sight): "
                << (all.ratio_max <= 1.2 ? "met" : "NOT met")
                << "; closest approach >= 0.3 m: " << (all.closest_min >= 0.3 ? "met" : "NOT met")
                << "\n";
    }
    if (!csv_path.empty()) writeCsv(csv_path, results);
    if (!png_path.empty()) writePicture(png_path, world, results);
    return mb::kExitOk;
  });
}
