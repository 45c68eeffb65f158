// marblebot-mission-oracle LOG --world FILE [--top-speed V]: the lower bound a mission run
// is compared with. From the run's lcm-logger file it takes where the marbles were
// collected (MARBLE_EVENT; evaluation only, the planner never sees this), solves the
// optimal tour from the robot start through them (Held–Karp on the oracle's shortest
// collision-free path lengths, planning/held_karp.h) and prints one JSON line: marbles,
// time of the last collection, the tour's length and its time at the top speed.
#include <CLI/CLI.hpp>
#include <iostream>
#include <lcm/lcm-cpp.hpp>
#include <marblebot/marble_event_t.hpp>
#include <nlohmann/json.hpp>

#include "common/cli.h"
#include "common/input_error.h"
#include "common/world.h"
#include "planning/held_karp.h"
#include "planning/oracle.h"

int main(int argc, char** argv) {
  using namespace marblebot;
  CLI::App app{"The oracle tour of a recorded mission run (its collected marbles)."};
  std::string log_path, world_path;
  double top_speed = 1.2;
  app.add_option("log", log_path, "the run's lcm-logger file")->required();
  app.add_option("--world", world_path, "the world of the run")->required();
  app.add_option("--top-speed", top_speed, "m/s (control's limit)")->capture_default_str();
  return runMain("marblebot-mission-oracle", app, argc, argv, [&] {
    const World world = loadWorld(world_path);
    lcm::LogFile log(log_path, "r");
    if (!log.good()) throw InputError(log_path, "", "cannot open the LCM log");
    std::vector<Vec2> marbles;
    double last = 0.0;
    while (const lcm::LogEvent* e = log.readNextEvent()) {
      if (e->channel != "MARBLE_EVENT") continue;
      marble_event_t m{};
      if (m.decode(e->data, 0, e->datalen) < 0 || !m.collected) continue;
      marbles.emplace_back(m.x, m.y);
      last = m.utime * 1e-6;
    }
    nlohmann::json out = {{"marbles", marbles.size()}, {"last_marble_time", last}};
    if (!marbles.empty() && marbles.size() <= planning::kHeldKarpMaxNodes) {
      const planning::Oracle oracle(world.grid, planning::OracleConfig{});
      const auto tour = planning::oracleTour(oracle, Vec2(world.robot_start.x, world.robot_start.y),
                                             marbles, top_speed);
      out["oracle_length"] = tour.tour.length;
      out["oracle_time"] = tour.time;
    }
    std::cout << out.dump() << std::endl;
    return kExitOk;
  });
}
