// The Simulator's sensors and odometry, in-process: the lidar and camera see the live
// scene (and stop seeing a marble once it is collected); odometry drifts as configured.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/simulator.h"
#include "test/sim/sim_fixture.h"

namespace marblebot::sim {
namespace {

using marblebot::testing::SimWorldTest;

class SimulatorSensingTest : public SimWorldTest {
 protected:
  // The beam nearest straight ahead and its angle.
  static std::pair<int, double> aheadBeam(const LidarConfig& c) {
    const int i = static_cast<int>(std::lround(-c.angle_min / c.angleIncrement()));
    return {i, c.angle_min + i * c.angleIncrement()};
  }
};

TEST_F(SimulatorSensingTest, LidarSeesWallsAndLiveMarblesOnly) {
  Simulator sim(openWorld(), quietConfig(), 1);  // walls' inner faces at x = ±9.9 m
  sim.resetWithMarbles({{0, Vec2{3.0, 0.0}, 0.5}});
  std::vector<float> ranges;
  sim.scan(&ranges);
  ASSERT_EQ(ranges.size(), 200u);
  const auto [ahead, angle] = aheadBeam(sim.config().lidar);
  // The marble's section at the beam height 0.4 m has radius sqrt(0.5² − 0.1²); the sensor
  // is 0.2 m ahead of the centre. (The robot has settled < 1 mm from the origin.)
  const double section = std::sqrt(0.25 - 0.01);
  EXPECT_NEAR(ranges[static_cast<std::size_t>(ahead)], 3.0 - 0.2 - section, 2e-3);
  for (int tick = 0; tick < 40 && sim.marblesRemaining() > 0; ++tick) {
    sim.command({1.0, 0.0});
    sim.advanceTick();
  }
  ASSERT_EQ(sim.marblesRemaining(), 0);
  sim.scan(&ranges);
  const Pose2D p = sim.truePose();
  const double to_wall = (9.9 - p.x - 0.2) / std::cos(angle + p.theta);
  EXPECT_NEAR(ranges[static_cast<std::size_t>(ahead)], to_wall, 5e-3);
}

TEST_F(SimulatorSensingTest, CameraFramesHaveTheConfiguredSizeAndSeeTheMarble) {
  Simulator sim(openWorld(), quietConfig(), 1);
  sim.resetWithMarbles({{0, Vec2{3.0, 0.0}, 0.5}});
  RgbImage image;
  sim.camera(&image);
  ASSERT_EQ(image.width, 320);
  ASSERT_EQ(image.height, 240);
  ASSERT_EQ(image.rgb.size(), 320u * 240u * 3u);
  // The image centre looks straight at the marble: blue dominates there.
  const std::size_t centre = (120u * 320u + 160u) * 3u;
  EXPECT_GT(image.rgb[centre + 2], 2 * image.rgb[centre]);
  EXPECT_GT(image.rgb[centre + 2], 2 * image.rgb[centre + 1]);
}

TEST_F(SimulatorSensingTest, SensorsFireAtTheirRates) {
  SimConfig config = quietConfig();
  config.camera.rate_hz = 5.0;  // every other tick
  Simulator sim(openWorld(), config, 1);
  int scans = 0, frames = 0;
  for (int tick = 0; tick < 10; ++tick) {
    scans += sim.lidarDue();
    frames += sim.cameraDue();
    sim.advanceTick();
  }
  EXPECT_EQ(scans, 10);
  EXPECT_EQ(frames, 5);
}

TEST_F(SimulatorSensingTest, OdometryNoiseAndScaleErrorsDrift) {
  const World world = openWorld();
  auto drive = [&](const SimConfig& config) {
    Simulator sim(world, config, 5);
    for (int tick = 0; tick < 50; ++tick) {
      sim.command({1.0, 0.0});
      sim.advanceTick();
    }
    return std::pair{sim.truePose(), sim.odomPose()};
  };
  const auto [truth, exact] = drive(quietConfig());
  EXPECT_NEAR(exact.x, truth.x, 1e-3);
  EXPECT_NEAR(exact.theta, truth.theta, 1e-4);

  // Slip noise: the heading error is a sum of per-step slips, so with the same seed (the
  // same draws) it scales with slip_sigma, and it is well above the exact odometry's.
  auto slipped = [&](double sigma) {
    SimConfig noisy = quietConfig();
    noisy.odometry.slip_sigma = sigma;
    return drive(noisy);
  };
  const auto [truth_n, odom_n] = slipped(0.01);
  const auto [truth_4, odom_4] = slipped(0.04);
  const double exact_error = std::abs(exact.theta - truth.theta);
  const double error_1 = std::abs(odom_n.theta - truth_n.theta);
  const double error_4 = std::abs(odom_4.theta - truth_4.theta);
  EXPECT_EQ(truth_4.x, truth_n.x) << "odometry noise never moves the robot";
  EXPECT_GT(error_1, 10 * exact_error + 1e-4) << "slip makes the heading drift";
  EXPECT_NEAR(error_4 / error_1, 4.0, 0.4) << "drift in proportion to slip_sigma";
  EXPECT_NEAR(odom_n.x, truth_n.x, 0.05);  // zero-mean slip at 250 Hz averages out
  const auto [truth_again, odom_again] = slipped(0.01);
  EXPECT_EQ(odom_again.x, odom_n.x) << "same seed, same draws";
  EXPECT_EQ(odom_again.theta, odom_n.theta);

  // A left wheel read 1 % fast: the odometry believes it turns right by about
  // 0.01 * 4.75 m / 0.34 m = 0.14 rad over the run (the true heading stays 0).
  SimConfig scaled = quietConfig();
  scaled.odometry.left_scale = 1.01;
  const auto [truth_s, odom_s] = drive(scaled);
  EXPECT_NEAR(truth_s.theta, 0.0, 1e-4);
  EXPECT_NEAR(odom_s.theta, -0.01 * (truth_s.x + 0.1) / 0.34, 0.01);
}

}  // namespace
}  // namespace marblebot::sim
