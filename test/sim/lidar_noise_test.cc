// The lidar's noise comes from the project's own normal draw (common/rng.h), so the same
// seed gives the same scan with any standard library; std::normal_distribution would not.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/rng.h"
#include "sim/lidar.h"
#include "test/sim/sensor_worlds.h"

namespace marblebot::sim {
namespace {

// A closed 6 m × 4 m room: every beam returns, so every beam draws one noise value.
GridMap closedRoom() {
  return testing::makeGrid(60, 40, 0.1, Vec2(-3.0, -2.0), [](double x, double y) {
    return std::fabs(x) > 2.9 || std::fabs(y) > 1.9;
  });
}

TEST(LidarNoise, IsTheProjectsStandardNormalBeamByBeam) {
  const GridMap grid = closedRoom();
  const Scene scene{&grid, 2.0, {}};
  LidarConfig config;
  config.noise_sigma = 0.01;
  LidarConfig exact = config;
  exact.noise_sigma = 0.0;
  const Pose2D robot{0.3, -0.2, 0.4};
  std::vector<float> truth, noisy;
  castScan(scene, robot, exact, nullptr, &truth);
  std::mt19937_64 lidar_rng(42), reference(42);
  castScan(scene, robot, config, &lidar_rng, &noisy);
  ASSERT_EQ(noisy.size(), truth.size());
  for (std::size_t i = 0; i < noisy.size(); ++i) {
    const double z = standardNormal(reference);
    ASSERT_NEAR(noisy[i] - truth[i], config.noise_sigma * z, 2e-6) << "beam " << i;
  }
  EXPECT_EQ(lidar_rng(), reference()) << "one draw per beam, no more";
}

// Pinned values: the first beams of seed 42 in the room above. A platform's own
// distribution (or any change to common/rng.h or to the order of the draws) moves them.
TEST(LidarNoise, FirstBeamsOfSeed42ArePinned) {
  const GridMap grid = closedRoom();
  const Scene scene{&grid, 2.0, {}};
  std::vector<float> noisy;
  std::mt19937_64 rng(42);
  castScan(scene, Pose2D{0.3, -0.2, 0.4}, LidarConfig{}, &rng, &noisy);
  ASSERT_GE(noisy.size(), 3u);
  EXPECT_FLOAT_EQ(noisy[0], 1.8491374f);
  EXPECT_FLOAT_EQ(noisy[1], 1.8583922f);
  EXPECT_FLOAT_EQ(noisy[2], 1.8540465f);
}

}  // namespace
}  // namespace marblebot::sim
