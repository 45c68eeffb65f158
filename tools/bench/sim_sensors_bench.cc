// marblebot-bench-sim-sensors: time per lidar scan and per camera frame.
// Worlds: a synthetic 850 × 560-cell building (10 cm cells, 48 rooms, pillars) with 20
// marbles; an open 30 m square (the lidar's worst case: every beam runs its full 10 m);
// the project's worlds/bigworld.yaml; and the original course's bigworld floor plan
// when ../shared/reference-worlds is present.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "common/data_path.h"
#include "common/world.h"
#include "sim/camera.h"
#include "sim/lidar.h"
#include "test/sim/sensor_worlds.h"

namespace marblebot::sim {
namespace {

using testing::discIsFree;
using testing::makeGrid;
using testing::randomMarbles;
using testing::syntheticBuilding;

// Random robot poses whose footprint is clear of walls (fixed seed).
std::vector<Pose2D> freePoses(const GridMap& grid, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(grid.origin().x(),
                                            grid.origin().x() + grid.widthMetres());
  std::uniform_real_distribution<double> uy(grid.origin().y(),
                                            grid.origin().y() + grid.heightMetres());
  std::uniform_real_distribution<double> ut(-3.14159, 3.14159);
  std::vector<Pose2D> poses;
  while (static_cast<int>(poses.size()) < count) {
    const Pose2D p{ux(rng), uy(rng), ut(rng)};
    if (discIsFree(grid, p.position(), 0.35)) poses.push_back(p);
  }
  return poses;
}

// Poses 2.5 m from each marble, facing it: frames where a marble fills much of the view.
std::vector<Pose2D> posesFacingMarbles(const GridMap& grid,
                                       const std::vector<SceneMarble>& marbles) {
  std::vector<Pose2D> poses;
  for (const SceneMarble& m : marbles) {
    for (int k = 0; k < 16; ++k) {
      const double a = k * 2.0 * 3.14159 / 16;
      const Vec2 p = m.position + 2.5 * Vec2(std::cos(a), std::sin(a));
      if (discIsFree(grid, p, 0.35)) {
        poses.push_back({p.x(), p.y(), a + 3.14159});
        break;
      }
    }
  }
  return poses;
}

struct Fixture {
  GridMap grid;
  Scene scene;
  std::vector<Pose2D> poses;
};

const Fixture& building() {
  static const Fixture f = [] {
    Fixture x{syntheticBuilding(1), {}, {}};
    x.scene = Scene{&x.grid, 2.0, randomMarbles(x.grid, 20, 0.5, 2)};
    x.poses = freePoses(x.grid, 256, 3);
    return x;
  }();
  return f;
}

const Fixture& buildingFacingMarbles() {
  static const Fixture f = [] {
    Fixture x{syntheticBuilding(1), {}, {}};
    x.scene = Scene{&x.grid, 2.0, randomMarbles(x.grid, 20, 0.5, 2)};
    x.poses = posesFacingMarbles(x.grid, x.scene.marbles);
    return x;
  }();
  return f;
}

const Fixture& openSquare() {
  static const Fixture f = [] {
    Fixture x{makeGrid(300, 300, 0.1, Vec2(-15, -15),
                       [](double px, double py) { return std::abs(px) > 14 || std::abs(py) > 14; }),
              {},
              {}};
    x.scene = Scene{&x.grid, 2.0, {}};
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(-3.0, 3.0), t(-3.14159, 3.14159);
    for (int i = 0; i < 64; ++i) x.poses.push_back({u(rng), u(rng), t(rng)});
    return x;
  }();
  return f;
}

// A world file (nullptr when absent) with 20 marbles and random free poses.
std::unique_ptr<Fixture> worldFixture(const std::string& path) {
  if (!std::filesystem::exists(path)) return nullptr;
  const World world = loadWorld(path);
  auto x = std::make_unique<Fixture>(Fixture{world.grid, {}, {}});
  x->scene = Scene{&x->grid, world.wall_height, randomMarbles(x->grid, 20, 0.5, 2)};
  x->poses = freePoses(x->grid, 256, 3);
  return x;
}

// The project's bigworld (850 × 560 cells of 10 cm, 14 rooms).
const Fixture* bigworld() {
  static const auto f = worldFixture(findDataFile("worlds/bigworld.yaml").value_or(""));
  return f.get();
}

// The reference floor plan of the original course (120 × 80 cells of 0.7056 m).
const Fixture* referenceBigworld() {
  static const auto f =
      worldFixture(findSharedFile("reference-worlds/bigworld_floor_plan.png").value_or(""));
  return f.get();
}

void runScan(benchmark::State& state, const Fixture& f, bool noise) {
  LidarConfig config;
  if (!noise) config.noise_sigma = 0.0;
  std::mt19937_64 rng(9);
  std::vector<float> ranges;
  std::size_t i = 0;
  for (auto _ : state) {
    castScan(f.scene, f.poses[i++ % f.poses.size()], config, &rng, &ranges);
    benchmark::DoNotOptimize(ranges.data());
  }
  state.counters["beams/s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * config.beams, benchmark::Counter::kIsRate);
}

void runFrame(benchmark::State& state, const Fixture& f, bool with_truth) {
  const CameraConfig config;
  RgbImage image;
  CameraTruth truth;
  std::size_t i = 0;
  for (auto _ : state) {
    renderCamera(f.scene, f.poses[i++ % f.poses.size()], config, &image,
                 with_truth ? &truth : nullptr);
    benchmark::DoNotOptimize(image.rgb.data());
  }
}

void BM_ScanBuilding(benchmark::State& s) { runScan(s, building(), true); }
void BM_ScanBuildingNoNoise(benchmark::State& s) { runScan(s, building(), false); }
void BM_ScanBuildingFacingMarble(benchmark::State& s) { runScan(s, buildingFacingMarbles(), true); }
void BM_ScanOpenSquareNoHits(benchmark::State& s) { runScan(s, openSquare(), true); }
void BM_FrameBuilding(benchmark::State& s) { runFrame(s, building(), false); }
void BM_FrameBuildingFacingMarble(benchmark::State& s) {
  runFrame(s, buildingFacingMarbles(), false);
}
void BM_FrameBuildingWithTruth(benchmark::State& s) { runFrame(s, building(), true); }
void BM_FrameOpenSquare(benchmark::State& s) { runFrame(s, openSquare(), false); }
void BM_ScanBigworld(benchmark::State& s) {
  if (bigworld() == nullptr) return s.SkipWithError("worlds/bigworld.yaml not found");
  runScan(s, *bigworld(), true);
}
void BM_FrameBigworld(benchmark::State& s) {
  if (bigworld() == nullptr) return s.SkipWithError("worlds/bigworld.yaml not found");
  runFrame(s, *bigworld(), false);
}
void BM_ScanReferenceBigworld(benchmark::State& s) {
  if (referenceBigworld() == nullptr) return s.SkipWithError("reference bigworld not found");
  runScan(s, *referenceBigworld(), true);
}
void BM_FrameReferenceBigworld(benchmark::State& s) {
  if (referenceBigworld() == nullptr) return s.SkipWithError("reference bigworld not found");
  runFrame(s, *referenceBigworld(), false);
}

BENCHMARK(BM_ScanBuilding)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ScanBuildingNoNoise)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ScanBuildingFacingMarble)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ScanOpenSquareNoHits)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ScanBigworld)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ScanReferenceBigworld)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FrameBuilding)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FrameBuildingFacingMarble)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FrameBuildingWithTruth)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FrameOpenSquare)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FrameBigworld)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FrameReferenceBigworld)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace marblebot::sim

BENCHMARK_MAIN();
