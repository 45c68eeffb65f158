// chain_probe burst --pid PID --count N: the realtime rule under a deliberately slow node.
// Waits for the node's HEARTBEAT, stops it (SIGSTOP), publishes a GOAL and N ticks of
// POSE_TRUTH + SCAN back to back, lets it go on (SIGCONT) and waits for the DRIVE that
// answers the newest tick, N - 1. Stopped, the node cannot keep up, whatever the machine
// load: the burst waits in its socket, and the node must answer the newest SCAN and count
// every other one as skipped (checked by chain_realtime_burst.sh from its exit summary).
// Exit 0 when DRIVE N - 1 came, 1 otherwise; prints how many DRIVEs came.
#include <signal.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>
#include <marblebot/drive_command_t.hpp>
#include <marblebot/heartbeat_t.hpp>
#include <marblebot/laser_scan_t.hpp>
#include <marblebot/nav_goal_t.hpp>
#include <marblebot/pose2d_t.hpp>

#include "common/cli.h"
#include "common/lcm_node.h"
#include "sim/lidar_config.h"
#include "test/support/messages.h"

namespace {

using namespace marblebot;

laser_scan_t makeScan(std::int64_t tick) {
  // An open room: nothing near.
  return test::scanMessage(tick, std::vector<float>(sim::LidarConfig{}.beams, 5.0f));
}

// Spins until `done` or `seconds` of wall time have passed (a bound, not a wait for
// anything to happen by itself: the loop ends as soon as the awaited message is in).
template <class Done>
bool spinUntil(LcmNode& node, Done done, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!done()) {
    if (std::chrono::steady_clock::now() > end || !node.spinOnce(50)) return false;
  }
  return true;
}

int burst(LcmNode& node, pid_t pid, const std::string& name, int count) {
  bool heard = false;
  int drives = 0;
  std::int64_t newest = -1;
  node.subscribe<heartbeat_t>("HEARTBEAT", [&](const heartbeat_t& h) { heard |= h.node == name; });
  node.subscribe<drive_command_t>("DRIVE", [&](const drive_command_t& d) {
    ++drives;
    newest = std::max(newest, d.tick);
  });
  if (!spinUntil(
          node, [&] { return heard; }, 20)) {
    std::cerr << "chain_probe: no HEARTBEAT from " << name << '\n';
    return 1;
  }
  if (kill(pid, SIGSTOP) != 0) {
    std::cerr << "chain_probe: cannot stop pid " << pid << '\n';
    return 1;
  }
  nav_goal_t goal{};
  goal.kind = nav_goal_t::KIND_WAYPOINT;
  goal.x = 3.0;
  goal.tolerance = 0.3;
  for (std::int64_t tick = 0; tick < count; ++tick) {
    goal.utime = tick * 100000;
    goal.tick = tick;
    node.publish("GOAL", goal);
    node.publish("POSE_TRUTH", test::poseMessage(tick));
    node.publish("SCAN", makeScan(tick));
  }
  kill(pid, SIGCONT);
  const bool answered = spinUntil(
      node, [&] { return newest == count - 1; }, 20);
  std::cout << "chain_probe: " << drives << " DRIVEs for " << count << " SCANs, newest tick "
            << newest << '\n';
  return answered ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"chain_probe: a burst of ticks to a stopped node (see the file's comment)"};
  app.require_subcommand(1);
  auto* cmd = app.add_subcommand("burst", "SIGSTOP the node, a burst of ticks, SIGCONT");
  int pid = 0, count = 100;
  std::string name = "marblebot-control", url;
  cmd->add_option("--pid", pid, "the node's process id")->required();
  cmd->add_option("--node", name, "the node's HEARTBEAT name")->capture_default_str();
  cmd->add_option("--count", count, "ticks in the burst")->capture_default_str();
  addLcmUrlOption(app, url);
  return runMain("chain_probe", app, argc, argv, [&] {
    LcmNode node("chain-probe", resolveLcmUrl(url));
    return burst(node, static_cast<pid_t>(pid), name, count);
  });
}
