// marblebot-bench-control: one controller step (scan features + FuzzyLite process) and the
// engine alone, on a realistic 200-beam scan of a room with a doorway.
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>

#include "control/control_config.h"
#include "control/controller.h"
#include "sim/lidar_config.h"

namespace ctl = marblebot::control;
using marblebot::Pose2D;
using marblebot::Vec2;

namespace {

// A 6 m × 4 m room seen from (1, 0), heading +x, with a marble 2 m ahead-left.
ctl::Scan roomScan() {
  ctl::Scan s;
  const marblebot::sim::LidarConfig lidar;  // the simulated lidar's geometry
  s.angle_min = lidar.angle_min;
  s.angle_increment = lidar.angleIncrement();
  s.range_min = lidar.range_min;
  s.range_max = lidar.range_max;
  s.mount = Vec2(lidar.mount_x, 0.0);
  for (int i = 0; i < lidar.beams; ++i) {
    const double a = s.angle_min + i * s.angle_increment;
    const double c = std::cos(a), sn = std::sin(a);
    double r = std::numeric_limits<double>::infinity();
    if (c > 1e-9) r = std::min(r, (4.8 - 0.2) / c);
    if (sn > 1e-9) r = std::min(r, 2.0 / sn);
    if (sn < -1e-9) r = std::min(r, -2.0 / sn);
    const Vec2 o(0.2, 0.0), d(c, sn), m(2.2, 0.6);
    const Vec2 w = o - m;
    const double b = w.dot(d), disc = b * b - (w.squaredNorm() - 0.25);
    if (disc >= 0 && -b - std::sqrt(disc) > 0) r = std::min(r, -b - std::sqrt(disc));
    s.ranges.push_back(r <= 10.0 ? static_cast<float>(r) : std::numeric_limits<float>::infinity());
  }
  return s;
}

ctl::FuzzyController makeController() {
  return ctl::FuzzyController(ctl::defaultControlConfig().controller);
}

void BM_ControllerStepWaypoint(benchmark::State& state) {
  auto controller = makeController();
  const ctl::Scan scan = roomScan();
  ctl::Goal goal{0, ctl::GoalKind::kWaypoint, Vec2(3.5, -1.0), 0.3};
  Pose2D pose;
  for (auto _ : state) {
    pose.theta = std::fmod(pose.theta + 0.01, 1.0);  // vary the goal bearing a little
    benchmark::DoNotOptimize(controller.step(scan, pose, goal));
  }
}
BENCHMARK(BM_ControllerStepWaypoint);

void BM_ControllerStepMarble(benchmark::State& state) {
  auto controller = makeController();
  const ctl::Scan scan = roomScan();
  ctl::Goal goal{0, ctl::GoalKind::kMarble, Vec2(2.2, 0.6), 0.0};
  Pose2D pose;
  for (auto _ : state) {
    pose.theta = std::fmod(pose.theta + 0.01, 1.0);
    benchmark::DoNotOptimize(controller.step(scan, pose, goal));
  }
}
BENCHMARK(BM_ControllerStepMarble);

void BM_EngineProcessOnly(benchmark::State& state) {
  auto controller = makeController();
  ctl::ScanFeatures f{0.8, 0.4, 1.2, 2.0, 3.0, 150, 0};
  ctl::GoalFeatures g;
  g.distance = 3.0;
  for (auto _ : state) {
    g.bearing = std::fmod(g.bearing + 0.01, 3.0);
    benchmark::DoNotOptimize(controller.evaluate(f, g));
  }
}
BENCHMARK(BM_EngineProcessOnly);

void BM_ScanFeaturesOnly(benchmark::State& state) {
  const ctl::Scan scan = roomScan();
  const ctl::ScanFeatureConfig config;
  for (auto _ : state) benchmark::DoNotOptimize(ctl::extractScanFeatures(scan, config));
}
BENCHMARK(BM_ScanFeaturesOnly);

}  // namespace

BENCHMARK_MAIN();
