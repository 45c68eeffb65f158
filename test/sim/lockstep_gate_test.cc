// The simulator's lockstep gate alone (no LCM, the wall clock passed in): only the DRIVE
// of the published tick counts, the wait times out, timeouts are logged sparingly; and
// the lockstep configuration check.
#include "sim/lockstep_gate.h"

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "sim/config.h"

namespace marblebot::sim {
namespace {

using Clock = LockstepGate::Clock;
using std::chrono::milliseconds;

TEST(LockstepGate, OnlyTheAnswerToThePublishedTickCounts) {
  LockstepGate gate(2.0);
  EXPECT_FALSE(gate.offer(0, {1.0, 0.0})) << "nothing published yet";
  gate.expect(5);
  EXPECT_FALSE(gate.offer(4, {1.0, 0.0})) << "a late answer to tick 4 is stale";
  EXPECT_FALSE(gate.offer(6, {1.0, 0.0})) << "an answer to a future tick is not this one";
  EXPECT_FALSE(gate.answered());
  EXPECT_TRUE(gate.offer(5, {0.3, -0.2}));
  EXPECT_TRUE(gate.offer(5, {0.4, 0.1})) << "a second answer replaces the first";
  ASSERT_TRUE(gate.answered());
  const DriveCommand c = gate.take();
  EXPECT_DOUBLE_EQ(c.linear, 0.4);
  EXPECT_DOUBLE_EQ(c.angular, 0.1);
  EXPECT_FALSE(gate.answered()) << "taken once";
}

TEST(LockstepGate, TheNextTickForgetsAnUntakenAnswerAndClearForgetsTheTick) {
  LockstepGate gate(2.0);
  gate.expect(1);
  ASSERT_TRUE(gate.offer(1, {1.0, 0.0}));
  gate.expect(1);  // republished after an interruption: the answer stays
  EXPECT_TRUE(gate.answered());
  gate.expect(2);
  EXPECT_FALSE(gate.answered()) << "tick 1's answer must not drive tick 2";
  gate.clear();
  EXPECT_FALSE(gate.offer(2, {1.0, 0.0})) << "after a reset nothing is expected";
  EXPECT_EQ(gate.expectedTick(), -1);
}

TEST(LockstepGate, TheWaitExpiresAfterTheTimeoutAndBoundsEachBlockingCall) {
  LockstepGate gate(0.5);
  const Clock::time_point t0{};
  gate.expect(0);
  gate.startWaiting(t0);
  EXPECT_FALSE(gate.expired(t0 + milliseconds(499)));
  EXPECT_TRUE(gate.expired(t0 + milliseconds(500)));
  EXPECT_EQ(gate.waitMs(t0), 100) << "at most one slice";
  EXPECT_NEAR(gate.waitMs(t0 + milliseconds(450)), 50, 1) << "no longer than the time left";
  EXPECT_EQ(gate.waitMs(t0 + milliseconds(600)), 1) << "never a busy zero";
  gate.startWaiting(t0 + milliseconds(600));  // a SIM_CONTROL interrupted: wait anew
  EXPECT_FALSE(gate.expired(t0 + milliseconds(700)));
}

TEST(LockstepGate, TimeoutsAreLoggedFirstThenEveryFiftieth) {
  LockstepGate gate(2.0);
  std::vector<int> logged;
  for (int i = 1; i <= 120; ++i) {
    if (gate.noteTimeout()) logged.push_back(i);
  }
  EXPECT_EQ(logged, (std::vector<int>{1, 51, 101}));
  EXPECT_EQ(gate.timeouts(), 120);
}

TEST(LockstepConfig, ALidarSlowerThanTheTickIsRefusedNamingTheField) {
  SimConfig config;
  EXPECT_NO_THROW(validateLockstepConfig(config, "sim.yaml"));
  config.lidar.rate_hz = 7.0;  // rounds to every tick at 0.1 s
  EXPECT_NO_THROW(validateLockstepConfig(config, "sim.yaml"));
  config.lidar.rate_hz = 5.0;
  try {
    validateLockstepConfig(config, "slow.yaml");
    FAIL() << "a 5 Hz lidar at a 10 Hz tick must be refused in lockstep";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "slow.yaml");
    EXPECT_EQ(e.field(), "lidar.rate_hz");
  }
  config.lidar.rate_hz = 10.0;
  config.lidar_enabled = false;
  try {
    validateLockstepConfig(config, "off.yaml");
    FAIL() << "no lidar at all cannot be lockstepped either";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "lidar.enabled");
  }
}

}  // namespace
}  // namespace marblebot::sim
