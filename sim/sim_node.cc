// marblebot-sim: the LCM node around the Simulator. It publishes SCAN, CAMERA, ODOM and
// POSE_TRUTH every tick, MARBLE_EVENT on collection, SIM_STATUS at 1 Hz of wall time, and
// takes DRIVE and SIM_CONTROL; realtime, fast or lockstep (DESIGN.md "Time, ticks and
// lockstep"). All decisions run on simulation time; the wall clock only paces realtime,
// bounds the lockstep waits and rates SIM_STATUS/HEARTBEAT, and is measured (the exit
// summary's timing_ms: physics, sensors, the lockstep wait, SCAN → DRIVE latency).
// Every tick's DRIVE is counted (HEARTBEAT, summary): answered, skipped (lockstep: none
// came in time; realtime: a newer one replaced it before the step) or late.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <marblebot/drive_command_t.hpp>
#include <marblebot/heartbeat_t.hpp>
#include <marblebot/sim_control_t.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include "common/cli.h"
#include "common/data_path.h"
#include "common/input_error.h"
#include "common/latest_input.h"
#include "common/lcm_node.h"
#include "common/log.h"
#include "common/log_limit.h"
#include "sim/lockstep_gate.h"
#include "sim/messages.h"
#include "sim/simulator.h"

namespace marblebot::sim {
namespace {

using Clock = std::chrono::steady_clock;
constexpr const char* kNodeName = "marblebot-sim";

struct Options {
  std::string world;
  std::string config;
  std::uint64_t seed = 1;
  std::string mode = "realtime";
  double rtf = 1.0;
  std::vector<std::string> expect;
  double lockstep_timeout = -1;  // < 0: from the config
  double max_sim_time = 600.0;
  std::string url;
};

double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// The wall clock LCM stamps received messages with (µs since the epoch).
std::int64_t wallUtime() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

nlohmann::json toJson(const DurationSamples& d) {
  return {{"count", d.count()},
          {"mean", d.mean()},
          {"p50", d.quantile(0.5)},
          {"p99", d.quantile(0.99)},
          {"max", d.quantile(1.0)}};
}

struct TimedDrive {
  std::int64_t tick = 0;
  DriveCommand command;
};

// The default world: the project's bigworld if it is there (by the data-file rule of
// common/data_path.h, never a source path compiled in), else the reference one.
std::string defaultWorld() {
  if (auto world = findDataFile("worlds/bigworld.yaml")) return *world;
  if (auto plan = findSharedFile("reference-worlds/bigworld_floor_plan.png")) return *plan;
  throw InputError("--world", "", "no default world found: pass --world FILE");
}

class SimNode {
 public:
  SimNode(Simulator& sim, const Options& options)
      : sim_(sim),
        options_(options),
        node_(kNodeName, resolveLcmUrl(options.url)),
        gate_(options.lockstep_timeout >= 0 ? options.lockstep_timeout
                                            : sim.config().timing.lockstep_timeout) {
    lockstep_ = options.mode == "lockstep";
    node_.subscribe<drive_command_t>("DRIVE", [this](const auto& m) { onDrive(m); });
    node_.subscribe<sim_control_t>("SIM_CONTROL", [this](const auto& m) { onControl(m); });
    node_.subscribe<heartbeat_t>("HEARTBEAT", [this](const auto& m) {
      if (m.node != kNodeName) heard_.insert(m.node);
    });
  }

  int run() {
    if (!waitForExpected()) {
      if (!LcmNode::stopRequested()) return kExitFailure;
      finish("signal");
      return kExitOk;
    }
    // Wall time (pacing, status, summary) counts from tick 0, after the expected nodes.
    start_wall_ = Clock::now();
    status_wall_ = start_wall_;
    node_.setState("running");
    logInfo("running ", sim_.world().name, " seed ", sim_.seed(), " in ", options_.mode, " mode, ",
            sim_.marblesTotal(), " marbles");
    std::string reason = "quit";
    while (true) {
      if (!node_.spinOnce(0) || quit_) {
        reason = quit_ ? "quit" : "signal";
        break;
      }
      applyControl();
      if (paused_) {
        service();
        node_.spinOnce(50);
        continue;
      }
      // Once per tick: after a SIM_CONTROL interrupted the wait, tick k's sensors are not
      // published (and their noise not drawn) a second time.
      if (published_tick_ != sim_.tick()) {
        const auto start = Clock::now();
        node_.timeWork([&] { publishTick(); });
        sensors_ms_.add(secondsSince(start) * 1e3);
        published_tick_ = sim_.tick();
      }
      if (sim_.allCollected()) {
        reason = "all_collected";
        awaitLastAnswer();
        break;
      }
      if (options_.max_sim_time > 0 && sim_.simTime() >= options_.max_sim_time - 1e-9) {
        reason = "max_sim_time";
        awaitLastAnswer();
        break;
      }
      const auto wait_start = Clock::now();
      if (!obtainCommand()) continue;  // interrupted by SIM_CONTROL: act on it first
      wait_ms_.add(secondsSince(wait_start) * 1e3);
      const auto step_start = Clock::now();
      node_.timeWork([&] {
        sim_.advanceTick();
        for (const auto& e : sim_.takeEvents()) {
          node_.publish("MARBLE_EVENT", toEventMessage(e));
          logInfo("marble ", e.id, " collected in room ", e.room, " at t = ", e.utime * 1e-6,
                  " s, ", e.remaining, " of ", e.total, " left");
        }
      });
      physics_ms_.add(secondsSince(step_start) * 1e3);
      node_.endTick();
      node_.setSimTime(sim_.utime());
      node_.setLastTick(sim_.tick());
      pace();
      service();
    }
    finish(reason);
    return kExitOk;
  }

 private:
  bool waitForExpected() {
    if (options_.expect.empty()) return true;
    node_.setState("starting");
    const double timeout = sim_.config().timing.expect_timeout;
    const auto start = Clock::now();
    while (!allHeard()) {
      if (!node_.spinOnce(100)) return false;
      if (secondsSince(start) > timeout) {
        std::string missing;
        for (const auto& n : options_.expect) {
          if (!heard_.count(n)) missing += (missing.empty() ? "" : ",") + n;
        }
        logError("no HEARTBEAT from ", missing, " within ", timeout, " s: giving up");
        return false;
      }
    }
    logInfo("heard every expected node");
    return true;
  }

  bool allHeard() const {
    for (const auto& n : options_.expect) {
      if (!heard_.count(n)) return false;
    }
    return true;
  }

  void onDrive(const drive_command_t& m) {
    const DriveCommand command{m.linear, m.angular};
    // Lockstep counts a missing DRIVE once, as the timeout of its tick.
    node_.ledger().received("DRIVE", m.tick, !lockstep_);
    // The first DRIVE of a SCAN's tick, however late (a realtime answer may come after
    // the next SCAN went out): a metric that left late answers out would flatter p99.
    if (const auto sent = scans_sent_.find(m.tick); sent != scans_sent_.end()) {
      scan_to_drive_ms_.add(static_cast<double>(node_.lastReceiveUtime() - sent->second) * 1e-3);
      scans_sent_.erase(sent);
    }
    if (lockstep_) {
      // Only the answer to the published tick counts; an older one came after the wait.
      if (!gate_.offer(m.tick, command) && m.tick < gate_.expectedTick()) {
        node_.ledger().lateArrival("DRIVE");
      }
      return;
    }
    // Realtime and fast: applied (and checked) at once, so the newest before a step is the
    // one it drives with; one replaced before the step counts as skipped.
    apply(command);
    if (latest_drive_.offer({m.tick, command})) node_.ledger().skipped("DRIVE", "superseded");
  }

  void apply(const DriveCommand& command) {
    if (!sim_.command(command)) {
      node_.countDropped();
      rejected_log_.warn("DRIVE: rejected linear = ", command.linear,
                         ", angular = ", command.angular);
    }
  }

  void onControl(const sim_control_t& m) {
    switch (m.command) {
      case sim_control_t::COMMAND_RESET:
        reset_ = m.has_seed ? std::optional<std::uint64_t>(static_cast<std::uint64_t>(m.seed))
                            : std::optional<std::uint64_t>(sim_.seed());
        break;
      case sim_control_t::COMMAND_PAUSE:
        pause_request_ = true;
        break;
      case sim_control_t::COMMAND_RESUME:
        pause_request_ = false;
        break;
      case sim_control_t::COMMAND_QUIT:
        quit_ = true;
        break;
      default:
        node_.countDropped();
        logWarn("SIM_CONTROL: unknown command ", static_cast<int>(m.command), ", dropped");
        return;
    }
    control_changed_ = true;
  }

  void applyControl() {
    if (!control_changed_) return;
    control_changed_ = false;
    if (reset_) {
      sim_.reset(*reset_);
      published_tick_ = -1;
      // realtime pacing and the status rate start over with simulation time.
      start_wall_ = Clock::now();
      paused_seconds_ = 0.0;
      pause_start_ = start_wall_;
      status_sim_ = 0.0;
      logInfo("reset with seed ", *reset_);
      reset_.reset();
      gate_.clear();
    }
    if (pause_request_ != paused_) {
      paused_ = pause_request_;
      // realtime pacing resumes where it stopped, not where the wall clock ran to.
      if (paused_) pause_start_ = Clock::now();
      if (!paused_) paused_seconds_ += secondsSince(pause_start_);
      node_.setState(paused_ ? "paused" : "running");
      logInfo(paused_ ? "paused" : "resumed", " at t = ", sim_.simTime(), " s");
    }
  }

  void publishTick() {
    if (sim_.lidarDue()) {
      sim_.scan(&ranges_);
      const laser_scan_t scan = toScanMessage(sim_, ranges_);
      // Before encoding and sending: both are on the way. The last 100 SCANs are kept.
      scans_sent_[scan.tick] = wallUtime();
      if (scans_sent_.size() > 100) scans_sent_.erase(scans_sent_.begin());
      node_.publish("SCAN", scan);
    }
    if (sim_.cameraDue()) {
      sim_.camera(&image_);
      node_.publish("CAMERA", toImageMessage(sim_, image_));
    }
    node_.publish("ODOM", toPoseMessage(sim_, sim_.odomPose(), sim_.odomTwist()));
    node_.publish("POSE_TRUTH", toPoseMessage(sim_, sim_.truePose(), sim_.trueTwist()));
    gate_.expect(sim_.tick());
  }

  // Takes the DRIVE for this tick. Returns false when a SIM_CONTROL arrived meanwhile.
  bool obtainCommand() {
    if (!lockstep_) {
      drain();
      if (auto drive = latest_drive_.take()) {
        node_.ledger().answered("DRIVE", drive->tick);
        // DRIVE k normally arrives while the sim paces k+1 (it stepped right after
        // publishing k); older than that, the robot drove on an old command for a tick.
        if (drive->tick < sim_.tick() - 1) node_.ledger().lateArrival("DRIVE");
      }
      return !control_changed_;
    }
    gate_.startWaiting(Clock::now());
    while (!gate_.answered()) {
      if (control_changed_ || LcmNode::stopRequested()) return false;
      const auto now = Clock::now();
      if (gate_.expired(now)) {
        node_.ledger().skipped("DRIVE", "timeout");
        if (gate_.noteTimeout()) {
          logWarn("lockstep: no DRIVE for tick ", sim_.tick(), " within ", gate_.timeoutSeconds(),
                  " s of wall time; holding the last command (", gate_.timeouts(), " timeouts)");
        }
        return true;
      }
      node_.spinOnce(gate_.waitMs(now));
      service();
    }
    apply(gate_.take());
    node_.ledger().answered("DRIVE", gate_.expectedTick());
    return true;
  }

  // Lockstep: the last tick published is answered, like every tick before it, before the
  // sim says it is stopping (its DRIVE is not applied: the run is over). Without the wait
  // the nodes' answers to it raced the "stopping" HEARTBEAT, on which the planner exits:
  // one of two determinism runs under load lacked the last GOAL, DRIVE, MISSION and the
  // planner's QUIT. A SIM_CONTROL meanwhile (that QUIT) does not cut the wait short.
  void awaitLastAnswer() {
    if (!lockstep_) return;
    gate_.startWaiting(Clock::now());
    while (!gate_.answered()) {
      if (LcmNode::stopRequested()) return;
      const auto now = Clock::now();
      if (gate_.expired(now)) {
        node_.ledger().skipped("DRIVE", "timeout");
        return;
      }
      node_.spinOnce(gate_.waitMs(now));
    }
    gate_.take();
    node_.ledger().answered("DRIVE", gate_.expectedTick());
  }

  // Handles every message already waiting, without blocking.
  void drain() {
    for (int i = 0; i < 1000 && node_.lcm().handleTimeout(0) > 0; ++i) {
    }
  }

  // realtime: wait (handling messages) until the wall clock catches up with sim time.
  void pace() {
    if (options_.mode != "realtime") return;
    const auto target =
        start_wall_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                          sim_.simTime() / options_.rtf + paused_seconds_));
    while (Clock::now() < target && !control_changed_) {
      const auto ms =
          std::chrono::duration_cast<std::chrono::milliseconds>(target - Clock::now()).count();
      if (!node_.spinOnce(static_cast<int>(std::clamp<long>(ms, 0, 100)))) return;
    }
  }

  void service() {
    const double dt = secondsSince(status_wall_);
    if (dt < 1.0 / sim_.config().timing.status_hz) return;
    const double rtf = (sim_.simTime() - status_sim_) / dt;
    status_sim_ = sim_.simTime();
    status_wall_ = Clock::now();
    last_rtf_ = rtf;
    node_.publish("SIM_STATUS", toStatusMessage(sim_, options_.mode, paused_, rtf));
  }

  void finish(const std::string& reason) {
    const double wall = secondsSince(start_wall_);
    node_.publish("SIM_STATUS", toStatusMessage(sim_, options_.mode, paused_, last_rtf_));
    node_.setState("stopping");
    node_.publishHeartbeat();
    const Pose2D p = sim_.truePose();
    const nlohmann::json summary{
        {"world", sim_.world().name},
        {"seed", sim_.seed()},
        {"mode", options_.mode},
        {"reason", reason},
        {"marbles_collected", sim_.marblesTotal() - sim_.marblesRemaining()},
        {"marbles_total", sim_.marblesTotal()},
        {"sim_time", static_cast<double>(sim_.utime()) / 1e6},
        {"ticks", sim_.tick()},
        {"distance", sim_.distanceDriven()},
        {"collisions", sim_.wallCollisions()},
        {"rejected_commands", sim_.rejectedCommands()},
        {"decode_errors", node_.counters().decode_errors},
        {"wall_time", wall},
        {"real_time_factor", wall > 0 ? sim_.simTime() / wall : 0.0},
        {"final_pose", {{"x", p.x}, {"y", p.y}, {"theta", p.theta}}},
        {"timing_ms",
         {{"sensors", toJson(sensors_ms_)},
          {"physics", toJson(physics_ms_)},
          {"wait", toJson(wait_ms_)},
          {"scan_to_drive", toJson(scan_to_drive_ms_)}}},
        {"lcm", nlohmann::json::parse(node_.summaryJson())}};
    std::cout << summary.dump() << std::endl;
    logInfo("stopped (", reason, ") at t = ", sim_.simTime(), " s");
  }

  Simulator& sim_;
  Options options_;
  LcmNode node_;
  LockstepGate gate_;
  LogLimit rejected_log_{3};
  bool lockstep_ = false;
  std::set<std::string> heard_;
  std::optional<std::uint64_t> reset_;
  bool pause_request_ = false, paused_ = false, quit_ = false, control_changed_ = false;
  std::int64_t published_tick_ = -1;
  Clock::time_point start_wall_, status_wall_, pause_start_;
  double status_sim_ = 0.0, last_rtf_ = 0.0, paused_seconds_ = 0.0;
  std::vector<float> ranges_;
  RgbImage image_;
  LatestInput<TimedDrive> latest_drive_;
  // SCAN → DRIVE: the wall time each SCAN not yet answered went out, by tick.
  std::map<std::int64_t, std::int64_t> scans_sent_;
  DurationSamples sensors_ms_, physics_ms_, wait_ms_, scan_to_drive_ms_;
};

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

}  // namespace
}  // namespace marblebot::sim

int main(int argc, char** argv) {
  using namespace marblebot;
  using namespace marblebot::sim;
  Options o;
  std::string expect;
  CLI::App app{
      "marblebot-sim: ODE simulation of the two-wheeled robot, its lidar, camera and "
      "odometry, and the marbles, on LCM. Publishes SCAN, CAMERA, ODOM, POSE_TRUTH every "
      "tick, MARBLE_EVENT, SIM_STATUS (1 Hz wall), HEARTBEAT; takes DRIVE and SIM_CONTROL. "
      "Exits when every marble is collected or at --max-sim-time, printing a one-line JSON "
      "summary on stdout. See docs/sim.md."};
  app.add_option("--world", o.world,
                 "world YAML or floor-plan PNG (default: worlds/bigworld.yaml, else the "
                 "reference bigworld)");
  app.add_option("--config", o.config, "YAML config over the defaults (see sim/sim.yaml)");
  app.add_option("--seed", o.seed, "seed of the marble positions and the sensor and odometry noise")
      ->capture_default_str();
  app.add_option("--mode", o.mode, "realtime, fast or lockstep")
      ->check(CLI::IsMember({"realtime", "fast", "lockstep"}))
      ->capture_default_str();
  app.add_option("--rtf", o.rtf, "realtime: simulated seconds per wall second")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--expect", expect,
                 "comma-separated node names whose HEARTBEAT the sim waits for before tick 0");
  app.add_option("--lockstep-timeout", o.lockstep_timeout,
                 "lockstep: wall seconds to wait for DRIVE of a tick before holding the last "
                 "command (default timing.lockstep_timeout, 2 s)");
  app.add_option("--max-sim-time", o.max_sim_time,
                 "stop after this many simulated seconds (0: never)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  addLcmUrlOption(app, o.url);
  return runMain("marblebot-sim", app, argc, argv, [&] {
    o.expect = splitList(expect);
    const std::string world_path = o.world.empty() ? defaultWorld() : o.world;
    const World world = loadWorld(world_path);
    const SimConfig config = o.config.empty() ? SimConfig{} : loadSimConfig(o.config);
    if (o.mode == "lockstep")
      validateLockstepConfig(config, o.config.empty() ? "--config" : o.config);
    Simulator sim(world, config, o.seed);
    SimNode node(sim, o);
    return node.run();
  });
}
