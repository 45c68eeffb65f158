#include <gtest/gtest.h>

#include <limits>

#include "perception/marble_fusion.h"
#include "synthetic.h"

namespace marblebot::perception {
namespace {

MarbleDetection at(double x, double y, MarbleSource s = MarbleSource::kLidar) {
  return {Vec2(x, y), s, 0.5};
}

TEST(MarbleFusion, ConfidenceGrowsWithSightingsAndIdsAreStable) {
  MarbleFusion fusion;
  fusion.addDetections(0, {at(3, 1)});
  ASSERT_EQ(fusion.tracks().size(), 1u);
  const int id = fusion.tracks()[0].id;
  const double c0 = fusion.tracks()[0].confidence;
  EXPECT_TRUE(fusion.confirmed().empty());  // one sighting is not enough
  fusion.addDetections(1, {at(3.05, 1.02, MarbleSource::kCamera)});
  fusion.addDetections(2, {at(2.98, 0.99)});
  ASSERT_EQ(fusion.tracks().size(), 1u);
  EXPECT_EQ(fusion.tracks()[0].id, id);
  EXPECT_GT(fusion.tracks()[0].confidence, c0);
  EXPECT_EQ(fusion.tracks()[0].lidar_hits, 2);
  EXPECT_EQ(fusion.tracks()[0].camera_hits, 1);
  ASSERT_EQ(fusion.confirmed().size(), 1u);
  EXPECT_NEAR(fusion.tracks()[0].position.x(), 3.0, 0.05);
}

TEST(MarbleFusion, TwoMarblesTwoTracks) {
  MarbleFusion fusion;
  for (int t = 0; t < 3; ++t) fusion.addDetections(t, {at(3, 1), at(3, 2.2)});
  ASSERT_EQ(fusion.tracks().size(), 2u);
  EXPECT_NE(fusion.tracks()[0].id, fusion.tracks()[1].id);
}

TEST(MarbleFusion, CollectedMarbleIsDropped) {
  MarbleFusion fusion;
  fusion.addDetections(0, {at(3, 1), at(-2, 5)});
  EXPECT_FALSE(fusion.markCollected(Vec2(10, 10)));
  EXPECT_TRUE(fusion.markCollected(Vec2(3.3, 1.1)));
  ASSERT_EQ(fusion.tracks().size(), 1u);
  EXPECT_NEAR(fusion.tracks()[0].position.x(), -2, 1e-9);
}

TEST(MarbleFusion, DroppedWhenTheLidarLooksThroughIt) {
  MarbleFusion fusion;
  fusion.addDetections(0, {at(3, 0)});
  fusion.addDetections(1, {at(3, 0)});
  // An empty world: every beam returns nothing, so the place of the marble is seen empty.
  const Scan empty = testing::makeScan({}, Pose2D{});
  const int drops = fusion.config().drop_misses;
  for (int t = 2; t < 2 + drops - 1; ++t) fusion.checkScan(t, empty, Pose2D{});
  EXPECT_EQ(fusion.tracks().size(), 1u);
  fusion.checkScan(2 + drops, empty, Pose2D{});
  EXPECT_TRUE(fusion.tracks().empty());
}

TEST(MarbleFusion, OnlyConsecutiveLookThroughsRemoveATrack) {
  MarbleFusion fusion;
  fusion.addDetections(0, {at(3, 0)});
  fusion.addDetections(1, {at(3, 0)});
  const Scan empty = testing::makeScan({}, Pose2D{});  // looks through its place
  // A wall at 2 m hides it: no look through, so the run of misses ends.
  const Scan hidden = testing::makeScan({{{{2, -10}, {2, 10}}}, {}}, Pose2D{});
  const int drops = fusion.config().drop_misses;
  std::int64_t t = 2;
  for (int round = 0; round < 5; ++round) {
    for (int k = 0; k < drops - 1; ++k) fusion.checkScan(t++, empty, Pose2D{});
    fusion.checkScan(t++, hidden, Pose2D{});
  }
  ASSERT_EQ(fusion.tracks().size(), 1u) << "misses spread over time must not add up";
  EXPECT_EQ(fusion.tracks()[0].misses, 0);
  for (int k = 0; k < drops - 1; ++k) fusion.checkScan(t++, empty, Pose2D{});
  EXPECT_EQ(fusion.tracks()[0].misses, drops - 1);
  fusion.checkScan(t++, empty, Pose2D{});
  EXPECT_TRUE(fusion.tracks().empty());
}

TEST(MarbleFusion, KeptWhenHiddenOrOutOfView) {
  MarbleFusion fusion;
  fusion.addDetections(0, {at(3, 0), at(-3, 0.0)});
  // A wall at x = 2 hides the first; the second is behind the robot (outside the 260°).
  const Scan scan = testing::makeScan({{{{2, -10}, {2, 10}}}, {}}, Pose2D{});
  for (int t = 1; t < 20; ++t) fusion.checkScan(t, scan, Pose2D{});
  EXPECT_EQ(fusion.tracks().size(), 2u);
}

}  // namespace
}  // namespace marblebot::perception
