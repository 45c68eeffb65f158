// SensorPairing: which pose goes with which scan and frame, in which order, and what is
// dropped (docs/perception.md, "Running it").
#include "perception/sensor_pairing.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace marblebot::perception {
namespace {

using Action = PairingEvent::Action;

Pose2D poseOf(std::int64_t tick) { return Pose2D{static_cast<double>(tick), 0.0, 0.0}; }

// Events as short words: "scan 3 @2" (processed with the pose of tick 2), "frame 3 drop
// no_pose", "restart 0".
std::vector<std::string> words(const std::vector<PairingEvent>& events) {
  std::vector<std::string> out;
  for (const auto& e : events) {
    const std::string what =
        (e.sensor == Sensor::kScan ? "scan " : "frame ") + std::to_string(e.tick);
    if (e.action == Action::kRestart) out.push_back("restart " + std::to_string(e.tick));
    if (e.action == Action::kDrop) out.push_back(what + " drop " + e.kind);
    if (e.action == Action::kProcess) {
      out.push_back(what + " @" + std::to_string(static_cast<long>(e.pose.x)));
    }
  }
  return out;
}

using Words = std::vector<std::string>;

TEST(SensorPairing, AScanWaitsForThePoseOfItsTick) {
  SensorPairing p;
  EXPECT_TRUE(p.addScan(0));
  EXPECT_TRUE(p.takeEvents().empty());
  p.addPose(0, poseOf(0));
  EXPECT_EQ(words(p.takeEvents()), Words{"scan 0 @0"});
  p.addPose(1, poseOf(1));  // a pose first is kept for its scan
  EXPECT_TRUE(p.addScan(1));
  EXPECT_EQ(words(p.takeEvents()), Words{"scan 1 @1"});
}

TEST(SensorPairing, ALostPoseFallsBackToTheLatestEarlierOne) {
  SensorPairing p;
  p.addPose(1, poseOf(1));
  p.addPose(2, poseOf(2));
  p.addScan(4);
  EXPECT_TRUE(p.takeEvents().empty());  // pose 4 may still come
  p.addPose(5, poseOf(5));              // it will not: the earlier pose 2, never the later 5
  EXPECT_EQ(words(p.takeEvents()), Words{"scan 4 @2"});
}

TEST(SensorPairing, NoEarlierPoseIsADropNotALaterPose) {
  SensorPairing p;
  p.addScan(3);
  p.addPose(4, poseOf(4));
  EXPECT_EQ(words(p.takeEvents()), Words{"scan 3 drop no_pose"});
}

TEST(SensorPairing, AtMostFiveScansWait) {
  SensorPairing p;
  p.addPose(0, poseOf(0));
  p.takeEvents();
  for (std::int64_t t = 1; t <= 5; ++t) p.addScan(t);
  EXPECT_TRUE(p.takeEvents().empty());
  p.addScan(6);  // the sixth pushes the oldest out: its pose never came
  EXPECT_EQ(words(p.takeEvents()), Words{"scan 1 drop no_pose"});
  EXPECT_EQ(p.waitingScans(), 5u);
}

TEST(SensorPairing, TheFrameOfATickGoesBeforeItsScan) {
  SensorPairing p;
  // The simulator's order: SCAN, CAMERA, then POSE_TRUTH.
  p.addScan(0);
  p.addFrame(0);
  EXPECT_TRUE(p.takeEvents().empty());
  p.addPose(0, poseOf(0));
  EXPECT_EQ(words(p.takeEvents()), (Words{"frame 0 @0", "scan 0 @0"}));
  // A frame first, then the pose: the frame still waits for the scan of its tick.
  p.addFrame(1);
  p.addPose(1, poseOf(1));
  EXPECT_TRUE(p.takeEvents().empty());
  p.addScan(1);
  EXPECT_EQ(words(p.takeEvents()), (Words{"frame 1 @1", "scan 1 @1"}));
}

TEST(SensorPairing, ALateFrameOrACameraTickWithoutAScanStillGoes) {
  SensorPairing p;
  p.addPose(0, poseOf(0));
  p.addScan(0);
  p.addFrame(0);  // after its scan went: at once
  EXPECT_EQ(words(p.takeEvents()), (Words{"scan 0 @0", "frame 0 @0"}));
  p.addPose(1, poseOf(1));
  p.addFrame(1);  // a camera tick the lidar skips: goes with the next scan
  EXPECT_TRUE(p.takeEvents().empty());
  p.addPose(2, poseOf(2));
  p.addScan(2);
  EXPECT_EQ(words(p.takeEvents()), (Words{"frame 1 @1", "scan 2 @2"}));
}

TEST(SensorPairing, FramesWithoutALidarDoNotPileUp) {
  SensorPairing p;
  for (std::int64_t t = 0; t <= 5; ++t) {
    p.addPose(t, poseOf(t));
    p.addFrame(t);
  }
  EXPECT_EQ(words(p.takeEvents()), Words{"frame 0 @0"});  // the sixth releases the oldest
}

TEST(SensorPairing, DuplicatesAreRefused) {
  SensorPairing p;
  p.addPose(0, poseOf(0));
  EXPECT_TRUE(p.addScan(0));
  EXPECT_FALSE(p.addScan(0));  // processed already
  EXPECT_TRUE(p.addScan(1));
  EXPECT_FALSE(p.addScan(1));  // waiting already
  EXPECT_TRUE(p.addFrame(1));
  EXPECT_FALSE(p.addFrame(1));
  EXPECT_EQ(words(p.takeEvents()), Words{"scan 0 @0"});
  p.addPose(1, poseOf(1));
  p.addPose(1, Pose2D{10.0, 0.0, 0.0});  // a pose again replaces it
  EXPECT_EQ(words(p.takeEvents()), (Words{"frame 1 @1", "scan 1 @1"}));
}

TEST(SensorPairing, ATickGoingBackRestartsTheStream) {
  SensorPairing p;
  for (std::int64_t t = 0; t < 3; ++t) {
    p.addPose(t, poseOf(t));
    p.addScan(t);
  }
  p.addScan(3);  // waits for pose 3, which the old stream never sends
  p.takeEvents();
  EXPECT_EQ(p.restarts(), 0);
  // A simulator reset: tick 0 again, with a new pose.
  EXPECT_TRUE(p.addScan(0));
  const auto events = p.takeEvents();
  EXPECT_EQ(words(events), (Words{"scan 3 drop restart", "restart 0"}));
  EXPECT_EQ(events[0].stream, 0);  // the drop belongs to the old stream
  EXPECT_EQ(events[1].stream, 1);
  EXPECT_EQ(p.restarts(), 1);
  p.addPose(0, Pose2D{7.0, 0.0, 0.0});  // the old pose 0 is gone
  const auto next = p.takeEvents();
  EXPECT_EQ(words(next), Words{"scan 0 @7"});
  EXPECT_EQ(next[0].stream, 1);
}

TEST(SensorPairing, APoseGoingBackRestartsToo) {
  SensorPairing p;
  p.addPose(5, poseOf(5));
  p.addScan(5);
  p.takeEvents();
  p.addPose(0, Pose2D{7.0, 0.0, 0.0});  // the reset's pose comes before its scan
  EXPECT_EQ(words(p.takeEvents()), Words{"restart 0"});
  p.addScan(0);
  EXPECT_EQ(words(p.takeEvents()), Words{"scan 0 @7"});
}

}  // namespace
}  // namespace marblebot::perception
