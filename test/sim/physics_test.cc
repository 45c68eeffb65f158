// The simulated robot against the physics it should obey, in-process (no LCM).
#include "sim/physics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/simulator.h"
#include "test/sim/sim_fixture.h"

namespace marblebot::sim {
namespace {

using marblebot::testing::SimWorldTest;

// Holds `command` for `seconds` (re-sent every step, as a controller would), then stops
// and lets the robot come to rest.
void driveFor(Simulator& sim, DriveCommand command, double seconds, double settle = 1.5) {
  const auto steps = static_cast<long>(std::lround(seconds / sim.config().physics.step));
  for (long i = 0; i < steps; ++i) {
    sim.command(command);
    sim.step();
  }
  const auto rest = static_cast<long>(std::lround(settle / sim.config().physics.step));
  for (long i = 0; i < rest; ++i) {
    sim.command({0.0, 0.0});
    sim.step();
  }
}

class PhysicsTest : public SimWorldTest {};

TEST_F(PhysicsTest, RestsLevelOnItsWheelsAndCaster) {
  Simulator sim(openWorld(), quietConfig(), 1);
  for (int i = 0; i < 500; ++i) sim.step();
  EXPECT_NEAR(sim.physics().chassisHeight(), 0.16, 0.005);
  EXPECT_LT(sim.physics().tilt(), 0.01);
  EXPECT_NEAR(sim.truePose().x, 0.0, 1e-3);
  EXPECT_NEAR(sim.truePose().y, 0.0, 1e-3);
}

TEST_F(PhysicsTest, OneMetrePerSecondForFiveSecondsIsFiveMetres) {
  Simulator sim(openWorld(), quietConfig(), 1);
  const auto steps = std::lround(5.0 / sim.config().physics.step);
  for (long i = 0; i < steps; ++i) {
    sim.command({1.0, 0.0});
    sim.step();
  }
  EXPECT_NEAR(sim.trueTwist().linear, 1.0, 0.02);
  driveFor(sim, {0.0, 0.0}, 0.0);  // stop and settle: the braking gives back the start-up lag
  const Pose2D p = sim.truePose();
  EXPECT_NEAR(p.x, 5.0, 0.1);
  EXPECT_NEAR(p.y, 0.0, 0.02);
  EXPECT_NEAR(p.theta, 0.0, 0.01);
  EXPECT_NEAR(sim.distanceDriven(), 5.0, 0.1);
  EXPECT_EQ(sim.wallCollisions(), 0);
  // Noise-free odometry agrees with the truth on a straight run.
  EXPECT_NEAR(sim.odomPose().x, p.x, 0.02);
}

TEST_F(PhysicsTest, SpinInPlaceFullTurnComesBack) {
  Simulator sim(openWorld(), quietConfig(), 1);
  driveFor(sim, {0.0, 1.0}, 2.0 * std::numbers::pi);
  const Pose2D p = sim.truePose();
  EXPECT_NEAR(angleDiff(0.0, p.theta), 0.0, 3.0 * std::numbers::pi / 180.0);
  EXPECT_NEAR(std::hypot(p.x, p.y), 0.0, 0.02);
}

TEST_F(PhysicsTest, QuarterTurnAtOneRadianPerSecond) {
  Simulator sim(openWorld(), quietConfig(), 1);
  driveFor(sim, {0.0, 1.0}, 0.5 * std::numbers::pi);
  EXPECT_NEAR(sim.truePose().theta, 0.5 * std::numbers::pi, 3.0 * std::numbers::pi / 180.0);
}

TEST_F(PhysicsTest, DeadmanStopsTheRobot) {
  Simulator sim(openWorld(), quietConfig(), 1);
  sim.command({1.0, 0.0});                   // once, never refreshed
  for (int i = 0; i < 100; ++i) sim.step();  // 0.4 s, ramping up at 2 m/s²
  EXPECT_GT(sim.trueTwist().linear, 0.7);
  for (int i = 0; i < 250; ++i) sim.step();  // to 1.4 s
  EXPECT_NEAR(sim.trueTwist().linear, 0.0, 0.01);
  const double x = sim.truePose().x;
  EXPECT_LT(x, 0.65);
  for (int i = 0; i < 250; ++i) sim.step();
  EXPECT_NEAR(sim.truePose().x, x, 0.005);
}

TEST_F(PhysicsTest, RejectedCommandsAreCountedAndNotApplied) {
  Simulator sim(openWorld(), quietConfig(), 1);
  EXPECT_FALSE(sim.command({std::nan(""), 0.0}));
  EXPECT_FALSE(sim.command({0.0, INFINITY}));
  EXPECT_FALSE(sim.command({500.0, 0.0}));
  for (int i = 0; i < 250; ++i) sim.step();
  EXPECT_EQ(sim.rejectedCommands(), 3);
  EXPECT_NEAR(sim.truePose().x, 0.0, 1e-3);
  // An over-limit but sane command is clamped to 1.2 m/s.
  EXPECT_TRUE(sim.command({3.0, 0.0}));
  EXPECT_DOUBLE_EQ(sim.activeCommand().linear, 1.2);
}

TEST_F(PhysicsTest, TouchingAMarbleCollectsIt) {
  Simulator sim(openWorld(), quietConfig(), 1);
  sim.resetWithMarbles({{0, Vec2{3.0, 0.0}, 0.5}, {0, Vec2{-4.0, 4.0}, 0.5}});
  ASSERT_EQ(sim.marblesRemaining(), 2);
  ASSERT_EQ(sim.scene().marbles.size(), 2u);
  std::vector<MarbleEvent> events;
  for (int tick = 0; tick < 40 && events.empty(); ++tick) {
    sim.command({1.0, 0.0});
    sim.advanceTick();
    events = sim.takeEvents();
  }
  ASSERT_EQ(events.size(), 1u);
  const MarbleEvent& e = events[0];
  EXPECT_EQ(e.id, 0);
  EXPECT_DOUBLE_EQ(e.position.x(), 3.0);
  EXPECT_TRUE(e.collected);
  EXPECT_EQ(e.remaining, 1);
  EXPECT_EQ(e.total, 2);
  // The chassis' top front edge (0.2225 m ahead, 0.245 m up) meets the sphere where its
  // section is 0.43 m wide, at a centre x of 2.35 m: after the 0.5 s ramp (0.25 m of lag)
  // about 2.6 s.
  EXPECT_GT(e.utime, 2'400'000);
  EXPECT_LT(e.utime, 2'800'000);
  EXPECT_EQ(sim.marblesRemaining(), 1);
  ASSERT_EQ(sim.scene().marbles.size(), 1u);
  EXPECT_EQ(sim.scene().marbles[0].id, 1);
  // Collected marbles are gone from physics: the robot drives on through, unhindered.
  for (int tick = 0; tick < 20; ++tick) {
    sim.command({1.0, 0.0});
    sim.advanceTick();
  }
  EXPECT_GT(sim.truePose().x, 4.0);
  EXPECT_NEAR(sim.truePose().y, 0.0, 0.02);
  EXPECT_TRUE(sim.takeEvents().empty());
}

TEST_F(PhysicsTest, StaysUprightThroughFullSpeedReversals) {
  Simulator sim(openWorld(), quietConfig(), 1);
  double max_tilt = 0.0;
  for (int tick = 0; tick < 300; ++tick) {
    const double v = (tick / 20) % 2 ? 1.2 : -1.2, w = (tick / 7) % 2 ? 2.0 : -2.0;
    sim.command({v, w});
    sim.advanceTick();
    max_tilt = std::max(max_tilt, sim.physics().tilt());
  }
  EXPECT_LT(max_tilt, 0.1);  // rad; without the ramp it reached 0.84
}

TEST_F(PhysicsTest, RampsAtTheAccelerationLimit) {
  Simulator sim(openWorld(), quietConfig(), 1);
  for (int i = 0; i < 50; ++i) {  // 0.2 s at 2 m/s² => 0.4 m/s
    sim.command({1.0, 0.0});
    sim.step();
  }
  EXPECT_NEAR(sim.profiledCommand().linear, 0.4, 1e-9);
  EXPECT_NEAR(sim.trueTwist().linear, 0.4, 0.02);
}

TEST_F(PhysicsTest, DrivingIntoAWallIsOneCollision) {
  Simulator sim(openWorld(60), quietConfig(), 1);  // walls 2.9 m from the start
  for (int tick = 0; tick < 60; ++tick) {
    sim.command({0.8, 0.0});
    sim.advanceTick();
  }
  EXPECT_EQ(sim.wallCollisions(), 1);
  EXPECT_LT(sim.truePose().x, 2.9 - 0.2);
  EXPECT_LT(sim.physics().tilt(), 0.3);
}

// A wall contact is a new collision only when the robot was clear of every wall for more
// than collision_release. Bumping the wall (50 steps forward at 8 rad/s, 50 back at 3) parts
// the robot from it for 88-97 steps; with the release at 90 steps, a contact again after
// exactly 90 is the same collision and one after 91 a new one.
TEST_F(PhysicsTest, ACollisionIsNewOnlyAfterMoreThanTheReleaseTimeApart) {
  SimConfig config = quietConfig();
  constexpr int kRelease = 90;  // steps
  config.physics.collision_release = kRelease * config.physics.step;
  Physics physics(openWorld(60), {}, config);
  int gap = 1 << 30, at_release = 0, new_ones = 0;
  for (int i = 0; i < 4000; ++i) {
    const double w = (i / 50) % 2 ? -3.0 : 8.0;
    physics.setWheelSpeeds(w, w);
    const StepContacts c = physics.step();
    if (c.wall_contact) {
      if (gap > 0) {  // a contact starts
        EXPECT_EQ(c.new_collision, gap > kRelease) << "step " << i << ", apart " << gap;
        at_release += gap == kRelease;
        new_ones += c.new_collision;
      }
      gap = 0;
    } else if (gap < (1 << 30)) {
      ++gap;
    }
  }
  EXPECT_GE(at_release, 1) << "no contact started exactly the release time apart";
  EXPECT_GE(new_ones, 5);
}

TEST_F(PhysicsTest, SameSeedSameCommandsSameBits) {
  const World world = openWorld(200, 5, 0.3);
  auto drive = [](Simulator& sim) {
    for (int tick = 0; tick < 60; ++tick) {
      sim.command({1.0, std::sin(0.1 * tick)});
      sim.advanceTick();
    }
    return std::tuple{sim.truePose().x, sim.truePose().y,       sim.truePose().theta,
                      sim.odomPose().x, sim.marblesRemaining(), sim.wallCollisions()};
  };
  for (bool quickstep : {false, true}) {
    SimConfig config;
    config.physics.quickstep = quickstep;
    Simulator a(world, config, 7), b(world, config, 7);
    const auto first = drive(a);
    EXPECT_EQ(first, drive(b)) << "quickstep " << quickstep;
    a.reset();  // a reset run is the same run again
    EXPECT_EQ(first, drive(a)) << "quickstep " << quickstep;
  }
}

TEST_F(PhysicsTest, ResetRestoresTheStart) {
  Simulator sim(openWorld(200, 3, 0.3), SimConfig{}, 3);
  const auto marbles = sim.marbles();
  for (int tick = 0; tick < 20; ++tick) {
    sim.command({1.0, 0.3});
    sim.advanceTick();
  }
  sim.reset();
  EXPECT_EQ(sim.tick(), 0);
  EXPECT_NEAR(sim.truePose().x, 0.0, 1e-9);
  ASSERT_EQ(sim.marbles().size(), marbles.size());
  EXPECT_EQ(sim.marbles()[0].marble.position.x(), marbles[0].marble.position.x());
  sim.reset(4);
  EXPECT_EQ(sim.seed(), 4u);
  EXPECT_NE(sim.marbles()[0].marble.position.x(), marbles[0].marble.position.x());
}

}  // namespace
}  // namespace marblebot::sim
