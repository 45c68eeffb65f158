// marblebot-control: SCAN + pose + GOAL in, DRIVE out, one DRIVE per SCAN tagged with its
// tick. All decisions are in marblebot_control (ControlLoop, FuzzyController); this file
// converts messages, validates them (a bad one is counted and dropped) and logs changes.
// Every SCAN is answered, or counted as skipped (HEARTBEAT, exit summary): held and then
// replaced by a newer one (lockstep, the sim moved on), or passed over for a newer one
// (--realtime: LCM's queue is drained first and only the newest SCAN is answered).
#include <cmath>
#include <iostream>
#include <marblebot/drive_command_t.hpp>
#include <marblebot/laser_scan_t.hpp>
#include <marblebot/nav_goal_t.hpp>
#include <marblebot/pose2d_t.hpp>

#include "common/cli.h"
#include "common/latest_input.h"
#include "common/lcm_node.h"
#include "common/log.h"
#include "common/log_limit.h"
#include "common/scan_message.h"
#include "control/control_config.h"
#include "control/control_loop.h"

namespace mb = marblebot;
namespace ctl = marblebot::control;

namespace {

constexpr const char* kName = "marblebot-control";
// goalProblem and the cast in onGoal rely on nav_goal_t's kinds being GoalKind's values.
static_assert(mb::nav_goal_t::KIND_NONE == static_cast<int>(ctl::GoalKind::kNone) &&
              mb::nav_goal_t::KIND_MARBLE == static_cast<int>(ctl::GoalKind::kMarble));

class ControlNode {
 public:
  ControlNode(const ctl::ControlConfig& config, const std::string& url, bool realtime)
      : realtime_(realtime),
        config_(config),
        controller_(config.controller),
        loop_(controller_, config.loop),
        node_(kName, url) {
    node_.subscribe<mb::laser_scan_t>(config_.channels.scan,
                                      [this](const mb::laser_scan_t& m) { onScan(m); });
    node_.subscribe<mb::pose2d_t>(config_.channels.pose,
                                  [this](const mb::pose2d_t& m) { onPose(m); });
    node_.subscribe<mb::nav_goal_t>(config_.channels.goal,
                                    [this](const mb::nav_goal_t& m) { onGoal(m); });
    node_.watchSim();
    mb::logInfo("engine ", config_.controller.engine_path, "; listening on ", config_.channels.scan,
                ", ", config_.channels.pose, ", ", config_.channels.goal, "; publishing ",
                config_.channels.drive);
  }

  int run() {
    node_.publishHeartbeat();  // lockstep waits for this before tick 0
    while (node_.spinOnce(100)) {
      if (!realtime_) continue;
      node_.drain();
      if (auto scan = latest_scan_.take()) {
        node_.timeWork([&] {
          if (auto out = loop_.offerScan(*scan)) publish(*out);
        });
      }
    }
    node_.setState("stopping");
    node_.publishHeartbeat();
    std::cout << node_.summaryJson() << std::endl;
    mb::logInfo("stopping: ", node_.counters().messages_in, " messages in, ",
                node_.counters().decode_errors, " decode errors, ", node_.counters().dropped,
                " dropped; ", node_.ledger().summary());
    return mb::kExitOk;
  }

 private:
  void drop(const std::string& channel, const char* why) {
    node_.countDropped();
    drop_log_.warn("dropped a message on ", channel, ": ", why);
  }

  void onScan(const mb::laser_scan_t& m) {
    ctl::Scan scan = mb::fromMessage(m);
    if (const char* problem = ctl::scanProblem(scan)) return drop(config_.channels.scan, problem);
    node_.ledger().received("SCAN", m.tick);
    if (realtime_) {
      if (latest_scan_.offer(std::move(scan))) node_.ledger().skipped("SCAN", "superseded");
      return;
    }
    if (loop_.heldScanTick() && *loop_.heldScanTick() < m.tick) {
      node_.ledger().skipped("SCAN", "superseded");  // held for a GOAL that never came
    }
    if (auto out = loop_.offerScan(scan)) publish(*out);
  }

  void onPose(const mb::pose2d_t& m) {
    if (const char* problem = ctl::poseProblem(m.x, m.y, m.theta, m.v, m.omega)) {
      return drop(config_.channels.pose, problem);
    }
    node_.setSimTime(m.utime);
    if (auto out = loop_.onPose({m.utime, {m.x, m.y, m.theta}, m.v, m.omega})) publish(*out);
  }

  void onGoal(const mb::nav_goal_t& m) {
    if (const char* problem = ctl::goalProblem(m.kind, m.x, m.y, m.tolerance)) {
      return drop(config_.channels.goal, problem);
    }
    ctl::Goal goal;
    goal.utime = m.utime;
    goal.kind = static_cast<ctl::GoalKind>(m.kind);
    goal.position = mb::Vec2(m.x, m.y);
    goal.tolerance = m.tolerance;
    if (auto out = loop_.offerGoal(goal, m.tick)) publish(*out);
  }

  void publish(const ctl::DriveOutput& out) {
    mb::drive_command_t cmd;
    cmd.utime = out.utime;
    cmd.tick = out.tick;
    cmd.linear = out.drive.linear;
    cmd.angular = out.drive.angular;
    node_.publish(config_.channels.drive, cmd);
    node_.setLastTick(out.tick);
    if (out.mode != ctl::Mode::kScanTimeout) {  // the deadman's stop answers no SCAN
      node_.ledger().answered("SCAN", out.tick);
      node_.endTick();
    }
    if (out.mode != last_mode_) {
      mb::logInfo("tick ", out.tick, ": ", ctl::modeName(out.mode));
      last_mode_ = out.mode;
    }
  }

  bool realtime_;
  ctl::ControlConfig config_;
  ctl::FuzzyController controller_;
  ctl::ControlLoop loop_;
  mb::LcmNode node_;
  ctl::Mode last_mode_ = ctl::Mode::kNoGoal;
  mb::LogLimit drop_log_{20};
  mb::LatestInput<ctl::Scan> latest_scan_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "marblebot-control: fuzzy obstacle avoidance and goal seeking (FuzzyLite).\n"
      "Subscribes SCAN, the pose channel (POSE_TRUTH) and GOAL; publishes one DRIVE per\n"
      "SCAN, tagged with its tick, clamped to the drive limits. Stops (zero DRIVE) without\n"
      "a GOAL, with a stale one, or when SCAN stops for the deadman time (sim time)."};
  std::string url;
  std::string config_path;
  std::string engine;
  std::string pose_channel;
  bool wait_goal = false;
  bool realtime = false;
  mb::addLcmUrlOption(app, url);
  app.add_option("--config", config_path, "YAML parameters (see control/control.yaml)");
  app.add_option(
      "--engine", engine,
      "FuzzyLite .fll engine (overrides the config; default " + ctl::defaultEnginePath() + ")");
  app.add_option("--pose-channel", pose_channel,
                 "pose source channel (overrides the config; default POSE_TRUTH)");
  app.add_flag("--wait-goal", wait_goal,
               "lockstep with a planner: answer SCAN k only once GOAL k is in");
  app.add_flag("--realtime", realtime,
               "realtime: answer only the newest SCAN waiting, count the others as skipped")
      ->excludes("--wait-goal");
  return mb::runMain(kName, app, argc, argv, [&] {
    ctl::ControlConfig config =
        config_path.empty() ? ctl::defaultControlConfig() : ctl::loadControlConfig(config_path);
    if (!engine.empty()) config.controller.engine_path = engine;
    if (!pose_channel.empty()) config.channels.pose = pose_channel;
    if (wait_goal) config.loop.wait_for_goal = true;
    ControlNode node(config, mb::resolveLcmUrl(url), realtime);
    return node.run();
  });
}
