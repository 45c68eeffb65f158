// marblebot-bench-sim: real-time factor of the simulator in-process (no LCM), for physics
// only, + lidar, + lidar + camera, with the time per scan and per frame. (It was
// `marblebot-sim --bench`; evaluation and benchmark code lives in tools/, not in the node.)
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "common/cli.h"
#include "common/data_path.h"
#include "common/world.h"
#include "sim/config.h"
#include "sim/simulator.h"

namespace marblebot::sim {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// CPU time of this thread: on a machine shared with other jobs the wall clock also counts
// the time the scheduler gave to others; the CPU time is what the simulator costs.
double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// A cheap deterministic wanderer, so the benchmark drives through rooms and into marbles
// instead of pushing against one wall: straight on while the map is free 1 m ahead,
// else turn on the spot.
DriveCommand wander(const Simulator& sim) {
  const Pose2D p = sim.truePose();
  const World& w = sim.world();
  for (double d : {0.4, 0.7, 1.0}) {
    for (double side : {-0.25, 0.0, 0.25}) {
      const Vec2 probe = toParent(p, Vec2{d, side});
      if (!w.isFree(probe)) return {0.0, 1.0};
    }
  }
  return {0.8, 0.0};
}

struct Result {
  std::string name;
  double sim_seconds = 0, wall = 0, cpu = 0, physics = 0, scan = 0, camera = 0;
  long scans = 0, frames = 0;
  int collected = 0;
  double rtf() const { return sim_seconds / wall; }
  double cpuRtf() const { return sim_seconds / cpu; }
};

Result run(const std::string& name, const World& world, SimConfig config, std::uint64_t seed,
           double seconds, bool lidar, bool camera) {
  config.lidar_enabled = lidar;
  config.camera_enabled = camera;
  Simulator sim(world, config, seed);
  Result r;
  r.name = name;
  std::vector<float> ranges;
  RgbImage image;
  const auto ticks = static_cast<long>(std::lround(seconds / config.timing.tick_period));
  const auto start = Clock::now();
  const double cpu_start = threadCpuSeconds();
  for (long k = 0; k < ticks; ++k) {
    if (sim.lidarDue()) {
      const auto t = Clock::now();
      sim.scan(&ranges);
      r.scan += secondsSince(t);
      ++r.scans;
    }
    if (sim.cameraDue()) {
      const auto t = Clock::now();
      sim.camera(&image);
      r.camera += secondsSince(t);
      ++r.frames;
    }
    sim.command(wander(sim));
    const auto t = Clock::now();
    sim.advanceTick();
    r.physics += secondsSince(t);
  }
  r.wall = secondsSince(start);
  r.cpu = threadCpuSeconds() - cpu_start;
  r.sim_seconds = sim.simTime();
  r.collected = sim.marblesTotal() - sim.marblesRemaining();
  return r;
}

// Prints a table (or, with json, one {"metric","value","unit"} object per line).
int runBench(const World& world, const SimConfig& config, std::uint64_t seed, double seconds,
             bool json) {
  const Result results[] = {
      run("physics", world, config, seed, seconds, false, false),
      run("physics+lidar", world, config, seed, seconds, true, false),
      run("physics+lidar+camera", world, config, seed, seconds, true, true),
  };
  if (json) {
    for (const auto& r : results) {
      auto line = [&](const std::string& metric, double value, const std::string& unit) {
        std::cout << nlohmann::json{{"metric", r.name + "." + metric},
                                    {"value", value},
                                    {"unit", unit}}
                         .dump()
                  << '\n';
      };
      line("real_time_factor", r.rtf(), "x");
      line("cpu_real_time_factor", r.cpuRtf(), "x");
      line("physics_step", 1e6 * r.physics / (r.sim_seconds / config.physics.step), "us");
      if (r.scans) line("scan", 1e6 * r.scan / r.scans, "us");
      if (r.frames) line("camera_frame", 1e3 * r.camera / r.frames, "ms");
    }
    return 0;
  }
  std::printf("world %s, %d marbles, seed %llu, %.0f s simulated per case, step %.3f s, %s\n",
              world.name.c_str(), world.marbles.count, static_cast<unsigned long long>(seed),
              seconds, config.physics.step,
              config.physics.quickstep ? "dWorldQuickStep" : "dWorldStep");
  std::printf("%-22s %10s %10s %10s %12s %10s %12s %10s\n", "case", "RTF", "CPU RTF", "wall s",
              "step us", "scan us", "frame ms", "collected");
  for (const auto& r : results) {
    const double step_us = 1e6 * r.physics / (r.sim_seconds / config.physics.step);
    std::printf("%-22s %10.1f %10.1f %10.2f %12.1f %10.1f %12.2f %10d\n", r.name.c_str(), r.rtf(),
                r.cpuRtf(), r.wall, step_us, r.scans ? 1e6 * r.scan / r.scans : 0.0,
                r.frames ? 1e3 * r.camera / r.frames : 0.0, r.collected);
  }
  return 0;
}

}  // namespace
}  // namespace marblebot::sim

int main(int argc, char** argv) {
  using namespace marblebot;
  std::string world_path;
  std::string config_path;
  std::uint64_t seed = 1;
  double seconds = 60.0;
  bool json = false;
  CLI::App app{
      "marblebot-bench-sim: the simulator's real-time factor in one process (no LCM) for "
      "physics only, + lidar, + lidar + camera, driven by a deterministic wanderer; time per "
      "physics step, scan and camera frame."};
  app.add_option("--world", world_path,
                 "world YAML or floor-plan PNG (default worlds/bigworld.yaml)");
  app.add_option("--config", config_path, "simulator YAML over the defaults (see sim/sim.yaml)");
  app.add_option("--seed", seed, "seed of the marbles and the noise")->capture_default_str();
  app.add_option("--seconds", seconds, "simulated seconds per case")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--json", json, "one {\"metric\",\"value\",\"unit\"} object per line");
  return runMain("marblebot-bench-sim", app, argc, argv, [&] {
    const World world =
        loadWorld(world_path.empty() ? dataFile("worlds/bigworld.yaml") : world_path);
    const sim::SimConfig config =
        config_path.empty() ? sim::SimConfig{} : sim::loadSimConfig(config_path);
    return sim::runBench(world, config, seed, seconds, json);
  });
}
