// marblebot-goal-tour: a stand-in for the planner until planning/ exists. It answers
// every SCAN with a GOAL (tagged with the scan's tick) that walks a fixed list of
// waypoints, moving on when the pose is within tolerance, and asks the sim to quit
// after the last one. The demo uses it to show the simulator, perception and fuzzy
// control working together; the mission of later issues replaces it.
#include <CLI/CLI.hpp>
#include <cmath>
#include <marblebot/heartbeat_t.hpp>
#include <marblebot/laser_scan_t.hpp>
#include <marblebot/nav_goal_t.hpp>
#include <marblebot/pose2d_t.hpp>
#include <marblebot/sim_control_t.hpp>
#include <sstream>
#include <vector>

#include "common/cli.h"
#include "common/geometry.h"
#include "common/input_error.h"
#include "common/lcm_node.h"
#include "common/log.h"

namespace {

using namespace marblebot;

// "x,y; x,y; ..." -> waypoints.
std::vector<Vec2> parseWaypoints(const std::string& text) {
  std::vector<Vec2> points;
  std::stringstream list(text);
  std::string item;
  while (std::getline(list, item, ';')) {
    if (item.find_first_not_of(" \t") == std::string::npos) continue;
    std::stringstream pair(item);
    double x = 0, y = 0;
    char comma = 0;
    if (!(pair >> x >> comma >> y) || comma != ',' || !std::isfinite(x) || !std::isfinite(y)) {
      throw InputError("--goals", "'" + item + "'", "expected 'x,y' in metres");
    }
    points.emplace_back(x, y);
  }
  if (points.empty()) throw InputError("--goals", "", "no waypoints");
  return points;
}

int run(LcmNode& node, const std::vector<Vec2>& waypoints, double tolerance) {
  std::size_t next = 0;
  bool have_pose = false, quit_sent = false, sim_stopping = false;
  Vec2 position = Vec2::Zero();
  node.subscribe<pose2d_t>("POSE_TRUTH", [&](const pose2d_t& pose) {
    position = {pose.x, pose.y};
    have_pose = true;
  });
  node.subscribe<heartbeat_t>("HEARTBEAT", [&](const heartbeat_t& beat) {
    if (beat.node == "marblebot-sim" && beat.state == "stopping") sim_stopping = true;
  });
  node.subscribe<laser_scan_t>("SCAN", [&](const laser_scan_t& scan) {
    if (have_pose && next < waypoints.size() && (position - waypoints[next]).norm() < tolerance) {
      logInfo("reached waypoint ", next + 1, " of ", waypoints.size(),
              " at t = ", scan.utime * 1e-6, " s");
      ++next;
    }
    nav_goal_t goal{};
    goal.utime = scan.utime;
    goal.tick = scan.tick;
    goal.target_id = -1;
    goal.tolerance = tolerance;
    goal.kind = next < waypoints.size() ? nav_goal_t::KIND_WAYPOINT : nav_goal_t::KIND_NONE;
    if (next < waypoints.size()) {
      goal.x = waypoints[next].x();
      goal.y = waypoints[next].y();
    }
    node.publish("GOAL", goal);
    node.setSimTime(scan.utime);
    node.setLastTick(scan.tick);
    if (next == waypoints.size() && !quit_sent) {
      sim_control_t quit{};
      quit.utime = scan.utime;
      quit.command = sim_control_t::COMMAND_QUIT;
      node.publish("SIM_CONTROL", quit);
      quit_sent = true;
      logInfo("tour complete: asked the simulator to quit");
    }
  });
  node.publishHeartbeat();
  while (!sim_stopping && node.spinOnce(100)) {
  }
  return next == waypoints.size() ? kExitOk : kExitFailure;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Publish GOAL waypoints in turn, one per SCAN tick, until the last is reached; then ask "
      "the simulator to quit. A stand-in for the planner."};
  std::string goals, url;
  double tolerance = 0.5;
  app.add_option("--goals", goals, "waypoints 'x,y; x,y; ...' in metres (world frame)")->required();
  app.add_option("--tolerance", tolerance, "m: a waypoint counts as reached this close")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  addLcmUrlOption(app, url);
  return runMain("marblebot-goal-tour", app, argc, argv, [&] {
    const auto waypoints = parseWaypoints(goals);
    LcmNode node("marblebot-goal-tour", resolveLcmUrl(url));
    return run(node, waypoints, tolerance);
  });
}
