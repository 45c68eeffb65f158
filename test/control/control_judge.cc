// control_judge: the planner's and the referee's side of the control integration tests,
// a real LCM process next to the real marblebot-sim (lockstep) and marblebot-control.
//
//   control_judge world --world W --scenario KIND:INDEX --marbles N --out PATH
//     writes a copy of world W whose robot starts where the scenario starts
//   control_judge run --world W [goal source] [checks]
//     publishes GOAL (refreshed with every POSE_TRUTH's utime, as a planner does) and
//     judges the run from POSE_TRUTH, MARBLE_EVENT, SCAN, DRIVE and HEARTBEAT; quits the
//     simulator at the end and takes the wall collisions from the SIM_STATUS it sends on
//     stopping; prints one JSON line; exit 0 pass, 1 fail.
//
// Goal sources: --scenario KIND:INDEX (eval_scenarios on W), --marble (marble 0 as the
// simulator spawns it for W and --seed: the referee may read the truth), --random N
// (N goals in free line of sight one after another, seeded), --goal X,Y.
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <marblebot/drive_command_t.hpp>
#include <marblebot/heartbeat_t.hpp>
#include <marblebot/laser_scan_t.hpp>
#include <marblebot/marble_event_t.hpp>
#include <marblebot/nav_goal_t.hpp>
#include <marblebot/pose2d_t.hpp>
#include <marblebot/sim_control_t.hpp>
#include <marblebot/sim_status_t.hpp>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "common/cli.h"
#include "common/input_error.h"
#include "common/lcm_node.h"
#include "common/log.h"
#include "common/rng.h"
#include "sim/config.h"
#include "sim/simulator.h"
#include "tools/eval/control_eval_scenarios.h"

namespace mb = marblebot;
namespace ctl = marblebot::control;
namespace fs = std::filesystem;

namespace {

constexpr const char* kName = "control_judge";

ctl::EvalScenario findScenario(const mb::World& world, const std::string& spec,
                               std::uint64_t seed) {
  const auto colon = spec.find(':');
  if (colon == std::string::npos) throw mb::InputError("--scenario", "", "expected KIND:INDEX");
  const std::string kind = spec.substr(0, colon);
  const int index = std::stoi(spec.substr(colon + 1));
  const mb::WallDistance walls(world.grid);
  std::vector<ctl::EvalScenario> list;
  if (kind == "room") list = ctl::roomScenarios(world, walls, index + 1, seed);
  if (kind == "doorway") list = ctl::doorwayScenarios(world, walls, seed);
  if (index < 0 || index >= static_cast<int>(list.size())) {
    throw mb::InputError("--scenario", "", "no scenario " + spec + " in " + world.source);
  }
  return list[static_cast<std::size_t>(index)];
}

// A copy of the world YAML with absolute image paths, a new start and a marble count.
void writeWorld(const std::string& world_path, const mb::Pose2D& start, int marbles,
                const std::string& out) {
  YAML::Node root = YAML::LoadFile(world_path);
  const fs::path dir = fs::absolute(world_path).parent_path();
  root["image"] = (dir / root["image"].as<std::string>()).string();
  if (root["rooms"]) root["rooms"] = (dir / root["rooms"].as<std::string>()).string();
  YAML::Node s(YAML::NodeType::Sequence);
  s.push_back(start.x);
  s.push_back(start.y);
  s.push_back(start.theta);
  root["robot"]["start"] = s;
  root["marbles"]["count"] = marbles;
  std::ofstream(out) << root << '\n';
}

// Goals in free line of sight of each other (and of the start), seeded.
std::vector<mb::Vec2> randomGoals(const mb::World& world, int n, std::uint64_t seed) {
  const mb::WallDistance walls(world.grid);
  std::mt19937_64 rng(seed);
  std::vector<mb::Vec2> goals;
  mb::Vec2 from = world.robot_start.position();
  const double w = world.grid.widthMetres();
  const double h = world.grid.heightMetres();
  const mb::Vec2 o = world.grid.origin();
  while (static_cast<int>(goals.size()) < n) {
    // The project's own draws (common/rng.h): the same goals with any standard library.
    const double gx = mb::uniform(rng, 0.0, w);
    const double gy = mb::uniform(rng, 0.0, h);
    const mb::Vec2 g(o.x() + gx, o.y() + gy);
    const double d = (g - from).norm();
    if (walls.coarse(g) < 0.7 || d < 1.5 || d > 8.0 || !walls.lineClear(from, g, 0.45)) continue;
    goals.push_back(g);
    from = g;
  }
  return goals;
}

struct Judge {
  std::vector<mb::Vec2> goals;
  bool marble = false;
  double tolerance = 0.3;
  double timeout = 60.0;          // s of simulation time for the whole run
  double stop_goal_after = -1.0;  // deadman: stop publishing GOAL after this sim time
  int garble = 0;                 // garbage messages to send on control's input channels

  // State.
  std::size_t next = 0;
  std::int64_t utime = 0;
  mb::pose2d_t pose{};
  bool collected = false;
  std::set<std::int64_t> scan_ticks;
  std::vector<std::int64_t> drive_ticks;
  std::int64_t drives = 0;
  std::int64_t untagged = 0;  // DRIVE with a tick no SCAN had, counted at the end
  std::int64_t moving_after_stale = 0;
  std::int64_t zero_after_stale = 0;
  std::int64_t control_decode_errors = 0;
  std::int64_t control_dropped = 0;
  std::int64_t control_last_tick = -1;
  std::int64_t control_beats = 0;  // HEARTBEATs of marblebot-control heard
  bool garbage_sent = false;
  bool sim_stopping = false;           // marblebot-sim's HEARTBEAT said "stopping"
  bool final_status = false;           // a SIM_STATUS came after QUIT was sent
  std::int64_t final_collisions = -1;  // wall collisions of that last SIM_STATUS
  double closest_goal = 1e9;
  double max_speed_before_stop = 0.0;
  std::string failure;
  bool done = false;
  bool reached_all = false;

  double simTime() const { return utime * 1e-6; }
  bool goalStopped() const { return stop_goal_after >= 0 && simTime() >= stop_goal_after; }
};

int runJudge(Judge& j, const std::string& url) {
  mb::LcmNode node(kName, url);
  node.subscribe<mb::pose2d_t>("POSE_TRUTH", [&](const mb::pose2d_t& m) {
    j.utime = m.utime;
    j.pose = m;
    if (!j.goalStopped())
      j.max_speed_before_stop = std::max(j.max_speed_before_stop, std::abs(m.v));
    if (j.next < j.goals.size()) {
      const mb::Vec2 g = j.goals[j.next];
      const double d = std::hypot(m.x - g.x(), m.y - g.y());
      j.closest_goal = std::min(j.closest_goal, d);
      if (!j.marble && d <= j.tolerance + 0.02) {
        if (++j.next == j.goals.size()) {
          j.reached_all = true;
          if (j.stop_goal_after < 0) j.done = true;
        }
      }
    }
    if (!j.goalStopped() && j.next < j.goals.size()) {
      mb::nav_goal_t goal{};
      goal.utime = m.utime;
      goal.tick = m.tick;
      goal.x = j.goals[j.next].x();
      goal.y = j.goals[j.next].y();
      goal.kind = j.marble ? mb::nav_goal_t::KIND_MARBLE : mb::nav_goal_t::KIND_WAYPOINT;
      goal.target_id = j.marble ? 0 : -1;
      goal.tolerance = j.tolerance;
      node.publish("GOAL", goal);
    }
    if (j.simTime() > j.timeout) j.done = true;
  });
  node.subscribe<mb::laser_scan_t>("SCAN",
                                   [&](const mb::laser_scan_t& m) { j.scan_ticks.insert(m.tick); });
  node.subscribe<mb::drive_command_t>("DRIVE", [&](const mb::drive_command_t& m) {
    ++j.drives;
    // Checked at the end: two senders' packets can reach this socket out of order (on
    // loopback each sender's CPU queues its own), so a DRIVE may come before its SCAN.
    j.drive_ticks.push_back(m.tick);
    // Deadman: once the last GOAL is older than control's 1 s, every DRIVE must be a stop.
    if (j.stop_goal_after >= 0 && m.utime * 1e-6 > j.stop_goal_after + 1.15) {
      const bool moving = std::abs(m.linear) > 1e-9 || std::abs(m.angular) > 1e-9;
      (moving ? j.moving_after_stale : j.zero_after_stale)++;
      if (j.zero_after_stale >= 20) j.done = true;
    }
  });
  bool quit_sent = false;
  // The 1 Hz SIM_STATUS of wall time may never come during a short run; the one that counts
  // is the last, which marblebot-sim sends when it stops, just before its "stopping"
  // HEARTBEAT (same socket, so in that order).
  node.subscribe<mb::sim_status_t>("SIM_STATUS", [&](const mb::sim_status_t& m) {
    if (quit_sent && !j.sim_stopping) {
      j.final_status = true;
      j.final_collisions = m.wall_collisions;
    }
  });
  node.subscribe<mb::marble_event_t>("MARBLE_EVENT", [&](const mb::marble_event_t& m) {
    if (m.collected && m.id == 0 && j.marble) {
      j.collected = true;
      j.done = true;
    }
  });
  node.subscribe<mb::heartbeat_t>("HEARTBEAT", [&](const mb::heartbeat_t& m) {
    if (m.node == "marblebot-sim" && m.state == "stopping" && quit_sent) j.sim_stopping = true;
    if (m.node != "marblebot-control") return;
    ++j.control_beats;
    j.control_decode_errors = m.decode_errors;
    j.control_dropped = m.dropped;
    j.control_last_tick = m.last_tick;
  });

  // Garbage on control's inputs: bytes that decode as nothing, and a GOAL of unknown kind.
  // Sent once control's HEARTBEAT is heard: it subscribes before its first HEARTBEAT, so
  // none of it can arrive before control listens.
  auto sendGarbage = [&] {
    for (int i = 0; i < j.garble; ++i) {
      const std::string junk = "not an lcm message " + std::to_string(i);
      for (const char* channel : {"SCAN", "GOAL", "POSE_TRUTH"}) {
        node.lcm().publish(channel, junk.data(), static_cast<unsigned>(junk.size()));
      }
      mb::nav_goal_t bad{};
      bad.kind = 42;
      node.publish("GOAL", bad);
    }
    j.garbage_sent = true;
  };

  // Bounded: by simulation time (POSE_TRUTH), and by silence: without a POSE_TRUTH for
  // kSilence of wall time the simulator is gone or stuck, and the judge says so.
  constexpr auto kSilence = std::chrono::seconds(10);
  using Clock = std::chrono::steady_clock;
  auto last_pose = Clock::now();
  std::int64_t last_utime = -1;
  // A run may be over (a fast lockstep scenario: 0.3 s of wall time) before control's first
  // HEARTBEAT: it goes on until the garbage is out, so that the counts can be judged.
  while ((!j.done || (j.garble > 0 && !j.garbage_sent)) && node.spinOnce(100)) {
    if (!j.garbage_sent && j.control_beats > 0) sendGarbage();
    if (j.utime != last_utime) {
      last_utime = j.utime;
      last_pose = Clock::now();
    } else if (Clock::now() - last_pose > kSilence) {
      j.failure = "no POSE_TRUTH for 10 s of wall time";
      break;
    }
  }
  // Stop the simulator and wait for its last word: the final SIM_STATUS, then "stopping".
  // QUIT goes again every second in case one is lost.
  mb::sim_control_t quit{};
  quit.utime = j.utime;
  quit.command = mb::sim_control_t::COMMAND_QUIT;
  quit_sent = true;
  for (auto start = Clock::now(); !j.sim_stopping && Clock::now() - start < kSilence;) {
    node.publish("SIM_CONTROL", quit);
    for (int k = 0; k < 10 && !j.sim_stopping && node.spinOnce(100); ++k) {
    }
  }

  // Control's counters after the run: the next HEARTBEAT it sends (1 Hz of wall time), and
  // with garbage sent, the HEARTBEATs until they show all of it (a loaded control may beat
  // before it has drained its queue), within kSilence.
  const std::int64_t beats = j.control_beats;
  const auto counted = [&j] {
    return j.control_decode_errors >= 3 * j.garble && j.control_dropped >= j.garble;
  };
  for (auto start = Clock::now(); (j.control_beats == beats || (j.garbage_sent && !counted())) &&
                                  Clock::now() - start < kSilence;) {
    if (!node.spinOnce(100)) break;
  }
  if (j.control_beats == beats && j.failure.empty())
    j.failure = "no HEARTBEAT of marblebot-control";

  if (j.marble && !j.collected) j.failure = "marble not collected";
  if (!j.marble && !j.reached_all && j.stop_goal_after < 0)
    j.failure = "goal " + std::to_string(j.next) + " not reached";
  if (!j.sim_stopping || !j.final_status) {
    j.failure = "no final SIM_STATUS from marblebot-sim after QUIT";
  } else if (j.final_collisions > 0) {
    j.failure = "wall collisions: " + std::to_string(j.final_collisions);
  }
  for (std::int64_t tick : j.drive_ticks) j.untagged += j.scan_ticks.count(tick) == 0;
  if (j.untagged > 0) j.failure = "DRIVE with a tick no SCAN had: " + std::to_string(j.untagged);
  if (j.drives == 0) j.failure = "no DRIVE";
  if (j.stop_goal_after >= 0) {
    if (j.moving_after_stale > 0) j.failure = "moving after the GOAL went stale";
    if (j.zero_after_stale < 20) j.failure = "too few stops after the GOAL went stale";
    if (std::abs(j.pose.v) > 0.05)
      j.failure = "robot still moving: v = " + std::to_string(j.pose.v);
    if (j.max_speed_before_stop < 0.3)
      j.failure = "the robot was not driving before the GOAL stopped";
  }
  // Exactly what was sent: three undecodable messages and one bad GOAL per garble.
  if (j.garble > 0 && (!j.garbage_sent || j.control_decode_errors != 3 * j.garble ||
                       j.control_dropped != j.garble)) {
    j.failure = "garbage not counted by marblebot-control (decode errors " +
                std::to_string(j.control_decode_errors) + ", dropped " +
                std::to_string(j.control_dropped) + ")";
  }
  const nlohmann::json result{{"pass", j.failure.empty()},
                              {"failure", j.failure},
                              {"sim_time", j.simTime()},
                              {"goals_reached", j.next},
                              {"goals", j.goals.size()},
                              {"marble_collected", j.collected},
                              {"collisions", j.final_collisions},
                              {"drives", j.drives},
                              {"scans", j.scan_ticks.size()},
                              {"control_decode_errors", j.control_decode_errors},
                              {"control_dropped", j.control_dropped},
                              {"closest_to_goal", j.closest_goal},
                              {"max_speed_before_goal_stopped", j.max_speed_before_stop},
                              {"final_pose", {j.pose.x, j.pose.y, j.pose.theta}}};
  std::cout << result.dump() << std::endl;
  return j.failure.empty() ? mb::kExitOk : mb::kExitFailure;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"control_judge: goal publisher and referee for the control integration tests"};
  app.require_subcommand(1);
  std::string url;
  mb::addLcmUrlOption(app, url);
  std::string world_path;
  std::string scenario;
  std::string out;
  std::uint64_t seed = 1;
  int marbles = 0;
  auto* world_cmd = app.add_subcommand("world", "write a world whose robot starts at a scenario");
  world_cmd->add_option("--world", world_path)->required();
  world_cmd->add_option("--scenario", scenario,
                        "start where this scenario starts (default: the world's start)");
  world_cmd->add_option("--seed", seed);
  world_cmd->add_option("--marbles", marbles);
  world_cmd->add_option("--out", out)->required();

  Judge judge;
  std::string goal_xy;
  int random_goals = 0;
  auto* run_cmd = app.add_subcommand("run", "publish GOAL and judge the run");
  run_cmd->add_option("--world", world_path)->required();
  run_cmd->add_option("--scenario", scenario);
  run_cmd->add_flag("--marble", judge.marble);
  run_cmd->add_option("--random", random_goals);
  run_cmd->add_option("--goal", goal_xy);
  run_cmd->add_option("--seed", seed);
  run_cmd->add_option("--tolerance", judge.tolerance);
  run_cmd->add_option("--timeout", judge.timeout, "s of simulation time");
  run_cmd->add_option("--stop-goal-after", judge.stop_goal_after, "s of simulation time");
  run_cmd->add_option("--garble", judge.garble);

  return mb::runMain(kName, app, argc, argv, [&] {
    const mb::World world = mb::loadWorld(world_path);
    if (*world_cmd) {
      const mb::Pose2D start =
          scenario.empty() ? world.robot_start : findScenario(world, scenario, seed).start;
      writeWorld(world_path, start, marbles, out);
      return mb::kExitOk;
    }
    if (!scenario.empty()) judge.goals = findScenario(world, scenario, seed).waypoints;
    if (random_goals > 0) judge.goals = randomGoals(world, random_goals, seed);
    if (!goal_xy.empty()) {
      const auto comma = goal_xy.find(',');
      judge.goals = {
          mb::Vec2(std::stod(goal_xy.substr(0, comma)), std::stod(goal_xy.substr(comma + 1)))};
    }
    if (judge.marble) {
      // The marble exactly as marblebot-sim spawns it for this world and seed (default config).
      mb::sim::Simulator sim(world, mb::sim::SimConfig{}, seed);
      if (sim.marbles().empty())
        throw mb::InputError(world_path, "marbles.count", "no marble to collect");
      judge.goals = {sim.marbles().front().marble.position};
    }
    if (judge.goals.empty())
      throw mb::InputError("run", "", "no goal: --scenario, --marble, --random or --goal");
    mb::logInfo(judge.goals.size(), " goal(s), first at (", judge.goals.front().x(), ", ",
                judge.goals.front().y(), ")");
    return runJudge(judge, mb::resolveLcmUrl(url));
  });
}
