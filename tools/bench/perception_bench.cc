// marblebot-bench-perception: Google Benchmark of the perception algorithms on sensor data
// rendered by the simulator's sensor code in the project's bigworld (σ = 0.01 m lidar
// noise): the σ estimate and each line algorithm per 200-beam scan, lidar marble detection per
// scan, camera marble detection per 320 × 240 frame. A fixed set of 64 poses, cycled.
#include <benchmark/benchmark.h>

#include <optional>
#include <random>

#include "common/world.h"
#include "perception/building_axes.h"
#include "perception/incremental_lines.h"
#include "perception/lidar_marbles.h"
#include "perception/pipeline.h"
#include "perception/scan_noise.h"
#include "perception/split_and_merge.h"
#include "sim/camera.h"
#include "sim/lidar.h"

#ifndef MARBLEBOT_WORLD
#define MARBLEBOT_WORLD "worlds/bigworld.yaml"
#endif

namespace {

using namespace marblebot;
using namespace marblebot::perception;

struct Data {
  World world;
  std::vector<Scan> scans;
  std::vector<std::vector<Segment>> segments;
  std::vector<std::vector<double>> open_angles;  // beams with no return, per scan
  std::vector<std::optional<Vec2>> axes;         // the building's axes, per scan
  std::vector<sim::RgbImage> images;
  std::vector<Pose2D> poses;
  sim::CameraConfig camera;
};

const Data& data() {
  static const Data d = [] {
    Data out;
    out.world = loadWorld(MARBLEBOT_WORLD);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const GridMap& g = out.world.grid;
    sim::Scene scene;
    scene.walls = &g;
    scene.wall_height = out.world.wall_height;
    sim::LidarConfig lidar;
    lidar.noise_sigma = 0.01;
    while (out.poses.size() < 64) {
      const Vec2 p(g.origin().x() + u(rng) * g.widthMetres(),
                   g.origin().y() + u(rng) * g.heightMetres());
      if (!g.isFree(p)) continue;
      const Pose2D pose{p.x(), p.y(), 2 * M_PI * u(rng)};
      // Two marbles ahead, so the detectors have work.
      scene.marbles.clear();
      for (int k = 0; k < 2; ++k) {
        const Vec2 m = toParent(pose, Vec2(2.0 + 3.0 * k, k ? 1.0 : -0.5));
        if (g.isFree(m)) scene.marbles.push_back({k, m, 0.5});
      }
      std::vector<float> ranges;
      sim::castScan(scene, pose, lidar, &rng, &ranges);
      Scan scan;
      scan.angle_min = lidar.angle_min;
      scan.angle_increment = lidar.angleIncrement();
      scan.range_min = lidar.range_min;
      scan.range_max = lidar.range_max;
      scan.mount = Vec2(lidar.mount_x, 0.0);
      scan.ranges = ranges;
      out.segments.push_back(splitSegments(scanPoints(scan, pose), scan.angle_increment));
      out.open_angles.push_back(noReturnAngles(scan));
      out.axes.push_back(
          buildingAxis(splitAndMerge(out.segments.back(), LineConfig{}), BuildingAxesConfig{}));
      out.scans.push_back(std::move(scan));
      sim::RgbImage image;
      sim::renderCamera(scene, pose, out.camera, &image);
      out.images.push_back(std::move(image));
      out.poses.push_back(pose);
    }
    return out;
  }();
  return d;
}

// The one fixture of every case: the 64 poses' data, cycled, one item per iteration.
// `work(k, n)` runs on pose k at iteration n and returns what it made (kept from the
// optimiser).
template <class Work>
void overPoses(benchmark::State& state, Work work) {
  const std::size_t poses = data().poses.size();
  std::size_t n = 0;
  for (auto _ : state) {
    auto made = work(n % poses, n);
    benchmark::DoNotOptimize(made);
    ++n;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_Preprocess(benchmark::State& state) {
  const Data& d = data();
  overPoses(state, [&](std::size_t k, std::size_t) {
    return splitSegments(scanPoints(d.scans[k], d.poses[k]), d.scans[k].angle_increment);
  });
}

void BM_IncrementalLines(benchmark::State& state) {
  const LineConfig config;
  overPoses(state, [&](std::size_t k, std::size_t) {
    return incrementalLines(data().segments[k], config);
  });
}

void BM_SplitAndMerge(benchmark::State& state) {
  const LineConfig config;
  overPoses(state,
            [&](std::size_t k, std::size_t) { return splitAndMerge(data().segments[k], config); });
}

void BM_NoiseEstimate(benchmark::State& state) {
  overPoses(state,
            [&](std::size_t k, std::size_t) { return estimateRangeNoise(data().segments[k]); });
}

// The building's axes of a sweep: its lines (split-and-merge) and their vote.
void BM_BuildingAxes(benchmark::State& state) {
  const LineConfig config;
  overPoses(state, [&](std::size_t k, std::size_t) {
    return buildingAxis(splitAndMerge(data().segments[k], config), BuildingAxesConfig{});
  });
}

void BM_LidarMarbles(benchmark::State& state) {
  const Data& d = data();
  overPoses(state, [&](std::size_t k, std::size_t) {
    LidarMarbleConfig config;
    config.building_axis = d.axes[k];
    config.sweep_beams = static_cast<int>(d.scans[k].ranges.size());
    return detectLidarMarbles(d.segments[k], d.scans[k].mount, d.poses[k], config,
                              d.open_angles[k]);
  });
}

void BM_CameraMarbles(benchmark::State& state) {
  const Data& d = data();
  CameraMarbleDetector detector;
  overPoses(state, [&](std::size_t k, std::size_t) {
    const auto& image = d.images[k];
    CameraFrame f;
    f.width = image.width;
    f.height = image.height;
    f.row_stride = 3 * image.width;
    f.fx = d.camera.fx();
    f.fy = d.camera.fy();
    f.cx = d.camera.cx();
    f.cy = d.camera.cy();
    f.rgb = image.rgb.data();
    return detector.detect(f, d.poses[k]);
  });
}

void BM_FullScanPipeline(benchmark::State& state) {
  const Data& d = data();
  Pipeline pipeline;
  overPoses(state, [&](std::size_t k, std::size_t n) {
    return pipeline.processScan(static_cast<std::int64_t>(n), d.scans[k], d.poses[k]);
  });
}

BENCHMARK(BM_Preprocess);
BENCHMARK(BM_IncrementalLines);
BENCHMARK(BM_SplitAndMerge);
BENCHMARK(BM_NoiseEstimate);
BENCHMARK(BM_BuildingAxes);
BENCHMARK(BM_LidarMarbles);
// Process CPU time: OpenCV may run work on its own threads, which thread time would miss.
// The 64 frames (15 MB) do not stay in the caches: each frame is read from memory, where a
// frame the node has just received and decoded would be in the cache (a pessimistic figure).
BENCHMARK(BM_CameraMarbles)->Unit(benchmark::kMicrosecond)->MeasureProcessCPUTime();
BENCHMARK(BM_FullScanPipeline)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
