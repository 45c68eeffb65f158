// sim_control_probe: drives marblebot-sim through SIM_CONTROL and checks each effect on
// its SIM_STATUS (never by sleeping): pause => simulation time stands still across two
// reports; resume => it moves again; reset with seed 42 (while paused) => back to t = 0;
// quit.
#include <CLI/CLI.hpp>
#include <chrono>
#include <functional>
#include <iostream>
#include <marblebot/sim_control_t.hpp>
#include <marblebot/sim_status_t.hpp>

#include "common/cli.h"
#include "common/lcm_node.h"

namespace {

using namespace marblebot;

int run(double timeout) {
  LcmNode node("sim_control_probe", resolveLcmUrl(""));
  std::vector<sim_status_t> statuses;
  node.subscribe<sim_status_t>("SIM_STATUS", [&](const sim_status_t& m) { statuses.push_back(m); });
  const auto start = std::chrono::steady_clock::now();
  // Waits for a new SIM_STATUS satisfying `ok`; false on timeout.
  auto await = [&](const std::string& what, const std::function<bool(const sim_status_t&)>& ok) {
    std::size_t seen = statuses.size();
    while (true) {
      for (; seen < statuses.size(); ++seen) {
        if (ok(statuses[seen])) return true;
      }
      const double t =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (t > timeout || !node.spinOnce(100)) {
        std::cout << "sim_control_probe: FAIL waiting for " << what << '\n';
        return false;
      }
    }
  };
  auto send = [&](std::int8_t command, bool has_seed = false, std::int64_t seed = 0) {
    sim_control_t m{};
    m.command = command;
    m.has_seed = has_seed;
    m.seed = seed;
    node.publish("SIM_CONTROL", m);
  };
  sim_status_t last;
  if (!await("a running sim", [&](const auto& s) {
        last = s;
        return s.utime > 0 && !s.paused;
      })) {
    return 1;
  }
  send(sim_control_t::COMMAND_PAUSE);
  if (!await("paused", [&](const auto& s) {
        last = s;
        return s.paused;
      }))
    return 1;
  if (!await("a second paused report", [](const auto& s) { return s.paused; })) return 1;
  if (statuses.back().utime != last.utime) {
    std::cout << "sim_control_probe: FAIL: time moved while paused (" << last.utime << " -> "
              << statuses.back().utime << ")\n";
    return 1;
  }
  const std::int64_t paused_at = last.utime;
  send(sim_control_t::COMMAND_RESUME);
  if (!await("resumed", [&](const auto& s) { return !s.paused && s.utime > paused_at; })) return 1;
  // Reset while paused: the sim starts over at t = 0 and stays paused there, which no
  // timing of the 1 Hz reports can confuse.
  send(sim_control_t::COMMAND_PAUSE);
  if (!await("paused again", [](const auto& s) { return s.paused; })) return 1;
  send(sim_control_t::COMMAND_RESET, true, 42);
  if (!await("reset to t = 0", [](const auto& s) { return s.paused && s.utime == 0; })) return 1;
  for (int i = 0; i < 3; ++i) send(sim_control_t::COMMAND_QUIT);
  std::cout << "sim_control_probe: pause held t = " << paused_at * 1e-6
            << " s, resume and reset took effect\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Checks pause, resume, reset and quit of marblebot-sim over LCM."};
  double timeout = 30;
  app.add_option("--timeout", timeout, "wall seconds before giving up");
  return runMain("sim_control_probe", app, argc, argv, [&] { return run(timeout); });
}
