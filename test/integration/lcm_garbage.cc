// lcm_garbage: sends the simulator what it must survive on DRIVE and SIM_CONTROL: random
// bytes, messages of the wrong type, NaN / infinite / absurd commands and an unknown
// control command, then one valid DRIVE. It waits (on the sim's own HEARTBEAT and
// SIM_STATUS counters, never on a sleep) until the sim has counted all of them, sends
// SIM_CONTROL quit, and exits 0 if every counter is what it should be.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <marblebot/drive_command_t.hpp>
#include <marblebot/heartbeat_t.hpp>
#include <marblebot/sim_control_t.hpp>
#include <marblebot/sim_status_t.hpp>
#include <random>
#include <vector>

#include "common/cli.h"
#include "common/lcm_node.h"

namespace {

using namespace marblebot;

constexpr int kRandomDrive = 5, kWrongTypeDrive = 2, kRandomControl = 3, kWrongTypeControl = 1;
constexpr int kBadValues = 4;  // NaN, NaN, inf, 1e6
constexpr int kUndecodable = kRandomDrive + kWrongTypeDrive + kRandomControl + kWrongTypeControl;

void publishRaw(LcmNode& node, const std::string& channel, const std::vector<std::uint8_t>& bytes) {
  node.lcm().publish(channel, bytes.data(), static_cast<unsigned>(bytes.size()));
}

int run(double timeout) {
  LcmNode node("lcm_garbage", resolveLcmUrl(""));
  bool sim_up = false;
  heartbeat_t last_beat;
  sim_status_t last_status;
  bool have_status = false;
  node.subscribe<heartbeat_t>("HEARTBEAT", [&](const heartbeat_t& m) {
    if (m.node != "marblebot-sim") return;
    sim_up = true;
    last_beat = m;
  });
  node.subscribe<sim_status_t>("SIM_STATUS", [&](const sim_status_t& m) {
    last_status = m;
    have_status = true;
  });
  const auto start = std::chrono::steady_clock::now();
  auto timed_out = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
           timeout;
  };
  while (!sim_up) {
    if (!node.spinOnce(100) || timed_out()) return 1;
  }
  std::mt19937_64 rng(1);
  for (int i = 0; i < kRandomDrive; ++i) {
    std::vector<std::uint8_t> bytes(1 + rng() % 64);
    for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
    publishRaw(node, "DRIVE", bytes);
  }
  heartbeat_t wrong;
  wrong.node = "impostor";
  for (int i = 0; i < kWrongTypeDrive; ++i) node.publish("DRIVE", wrong);
  for (int i = 0; i < kRandomControl; ++i) {
    std::vector<std::uint8_t> bytes(1 + rng() % 32);
    for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
    publishRaw(node, "SIM_CONTROL", bytes);
  }
  drive_command_t drive{};
  node.publish("SIM_CONTROL", drive);  // a DRIVE on SIM_CONTROL: wrong type
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double v : {nan, 0.0, std::numeric_limits<double>::infinity(), 1e6}) {
    drive.linear = v;
    drive.angular = v == 0.0 ? nan : 0.0;
    node.publish("DRIVE", drive);
  }
  sim_control_t unknown{};
  unknown.command = 99;
  node.publish("SIM_CONTROL", unknown);
  drive.linear = 0.2;
  drive.angular = 0.0;
  node.publish("DRIVE", drive);

  // The sim reports its counters at 1 Hz; wait until they have caught up.
  while (!(have_status && last_status.rejected_commands >= kBadValues &&
           last_beat.decode_errors >= kUndecodable && last_beat.dropped >= kBadValues + 1)) {
    if (!node.spinOnce(100) || timed_out()) break;
  }
  std::cout << "lcm_garbage: sim counted " << last_beat.decode_errors << " undecodable, "
            << last_beat.dropped << " dropped, "
            << (have_status ? last_status.rejected_commands : -1) << " rejected commands\n";
  sim_control_t quit{};
  quit.command = sim_control_t::COMMAND_QUIT;
  for (int i = 0; i < 3; ++i) node.publish("SIM_CONTROL", quit);
  const bool ok = have_status && last_status.rejected_commands == kBadValues &&
                  last_beat.decode_errors == kUndecodable && last_beat.dropped == kBadValues + 1;
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Sends garbage on DRIVE and SIM_CONTROL and checks the sim counted it."};
  double timeout = 20;
  app.add_option("--timeout", timeout, "wall seconds before giving up");
  return runMain("lcm_garbage", app, argc, argv, [&] { return run(timeout); });
}
