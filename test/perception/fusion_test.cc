#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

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

// A track's centre and radius are running means of its sightings, a lidar sighting weighing
// 1 and a camera one camera_weight: the second lidar sighting moves them halfway, a camera
// one after two lidar ones by 0.3 / 2.3 of the way.
TEST(MarbleFusion, PositionAndRadiusAreWeightedRunningMeans) {
  MarbleFusion fusion;
  fusion.addDetections(0, {{Vec2(3.0, 1.0), MarbleSource::kLidar, 0.49}});
  fusion.addDetections(1, {{Vec2(3.1, 1.0), MarbleSource::kLidar, 0.51}});
  ASSERT_EQ(fusion.tracks().size(), 1u);
  EXPECT_NEAR(fusion.tracks()[0].position.x(), 3.05, 1e-12);
  EXPECT_NEAR(fusion.tracks()[0].radius, 0.50, 1e-12);
  fusion.addDetections(2, {{Vec2(3.2, 1.2), MarbleSource::kCamera, 0.56}});
  ASSERT_EQ(fusion.tracks().size(), 1u);
  const double k = 0.3 / 2.3;
  EXPECT_NEAR(fusion.tracks()[0].position.x(), 3.05 + k * 0.15, 1e-12);
  EXPECT_NEAR(fusion.tracks()[0].position.y(), 1.0 + k * 0.2, 1e-12);
  EXPECT_NEAR(fusion.tracks()[0].radius, 0.50 + k * 0.06, 1e-12);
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

namespace marblebot::perception {
namespace {

// The camera's confirmation of lidar-only tracks (docs/perception.md, Fusion).
MarbleDetection seen(double x, double y, MarbleSource s = MarbleSource::kLidar) {
  return {Vec2(x, y), s, 0.5};
}

const CameraView kCamera{0.2, 0.5236};  // the simulator's: 60° field of view

TEST(CameraConfirmation, ALidarOnlyTrackIsACandidateWithLowConfidence) {
  MarbleFusion fusion;
  fusion.addDetections(0, {seen(4, 0)});
  fusion.addDetections(1, {seen(4, 0)});
  ASSERT_EQ(fusion.tracks().size(), 1u);
  EXPECT_EQ(fusion.status(fusion.tracks()[0]), TrackStatus::kCandidate);
  EXPECT_NEAR(fusion.tracks()[0].confidence, 0.3 * (1 - std::exp(-2.0 / 3.0)), 1e-12);  // 0.146
  EXPECT_TRUE(fusion.confirmed().empty());
  ASSERT_EQ(fusion.published().size(), 1u);
  // The camera sees it: confirmed, with the full confidence of three sightings.
  fusion.addDetections(2, {seen(4.1, 0.05, MarbleSource::kCamera)});
  EXPECT_EQ(fusion.status(fusion.tracks()[0]), TrackStatus::kConfirmed);
  EXPECT_NEAR(fusion.tracks()[0].confidence, 1 - std::exp(-1.0), 1e-12);  // 0.632
  EXPECT_EQ(fusion.confirmed().size(), 1u);
}

TEST(CameraConfirmation, TheCameraRefutesACandidateInPlainViewAndASightingRevivesIt) {
  MarbleFusion fusion;
  // A ragged wall's arc at 4 m ahead, seen twice by the lidar; the sweep reaches it.
  const Scan arc = testing::makeScan({{}, {{Vec2(4, 0), 0.49}}}, Pose2D{});
  for (int t = 0; t < 2; ++t) {
    fusion.addDetections(t, {seen(4, 0)});
    fusion.checkScan(t, arc, Pose2D{});
  }
  fusion.checkFrame(kCamera, Pose2D{});  // one frame without blue there: not yet
  EXPECT_EQ(fusion.status(fusion.tracks()[0]), TrackStatus::kCandidate);
  EXPECT_EQ(fusion.tracks()[0].camera_misses, 1);
  fusion.checkFrame(kCamera, Pose2D{});  // the second: refuted, out of MARBLES
  EXPECT_TRUE(fusion.tracks()[0].refuted);
  EXPECT_TRUE(fusion.published().empty());
  // The lidar's further arcs there stay unpublished (no new track, no new id).
  fusion.addDetections(3, {seen(4.05, 0)});
  ASSERT_EQ(fusion.tracks().size(), 1u);
  EXPECT_TRUE(fusion.published().empty());
  // A camera sighting revives it, confirmed.
  fusion.addDetections(4, {seen(4.1, 0, MarbleSource::kCamera)});
  EXPECT_FALSE(fusion.tracks()[0].refuted);
  EXPECT_EQ(fusion.status(fusion.tracks()[0]), TrackStatus::kConfirmed);
}

TEST(CameraConfirmation, NoEvidenceWhereTheCameraCouldNotSee) {
  const Scan open = testing::makeScan({{}, {{Vec2(4, 0), 0.49}}}, Pose2D{});
  const Scan wall_in_front = testing::makeScan({{{Vec2(2, -3), Vec2(2, 3)}}, {}}, Pose2D{});
  // A wall at 2 m that ends on the marble's bearing: it hides the marble's right half (the
  // beams at lower bearings) or its left half.
  const Scan right_hidden =
      testing::makeScan({{{Vec2(2, -3), Vec2(2, 0.0)}}, {{Vec2(4, 0), 0.49}}}, Pose2D{});
  const Scan left_hidden =
      testing::makeScan({{{Vec2(2, 0.0), Vec2(2, 3)}}, {{Vec2(4, 0), 0.49}}}, Pose2D{});
  struct Case {
    const char* what;
    Vec2 where;
    const Scan* scan;
  };
  // Centre 27.5° off the camera's axis 4 m away: the disc (7.2° in radius) reaches past the
  // 30° edge of the view, so a frame without it says nothing; the lidar sees it there.
  const Vec2 at_edge = Vec2(kCamera.mount_x, 0) + 4.0 * Vec2(std::cos(0.48), std::sin(0.48));
  const Scan edge = testing::makeScan({{}, {{at_edge, 0.49}}}, Pose2D{});
  const std::vector<Case> cases{
      {"out of the field of view (40° off the axis)", Vec2(4 * std::cos(0.7), 4 * std::sin(0.7)),
       &open},
      {"cut by the edge of the field of view", at_edge, &edge},
      {"beyond the check range (9 m)", Vec2(9.2, 0), &open},
      {"closer than 1 m", Vec2(1.0, 0), &open},
      {"behind a wall the lidar sees at 2 m", Vec2(4, 0), &wall_in_front},
      {"its right half behind a wall end", Vec2(4, 0), &right_hidden},
      {"its left half behind a wall end", Vec2(4, 0), &left_hidden},
      {"no sweep yet", Vec2(4, 0), nullptr},
  };
  for (const Case& c : cases) {
    MarbleFusion fusion;
    for (int t = 0; t < 2; ++t) {
      fusion.addDetections(t, {seen(c.where.x(), c.where.y())});
      if (c.scan) fusion.checkScan(t, *c.scan, Pose2D{});
    }
    for (int f = 0; f < 5; ++f) fusion.checkFrame(kCamera, Pose2D{});
    ASSERT_EQ(fusion.tracks().size(), 1u) << c.what;
    EXPECT_EQ(fusion.tracks()[0].camera_misses, 0) << c.what;
    EXPECT_EQ(fusion.status(fusion.tracks()[0]), TrackStatus::kCandidate) << c.what;
  }
}

// The beams of a candidate's span in `scan`, as the fusion takes them: within half its
// angular radius (a 0.5 m marble) of its bearing.
std::pair<int, int> beamSpan(const Scan& scan, const Vec2& marble) {
  const Vec2 to = marble - scan.mount;
  const double bearing = std::atan2(to.y(), to.x());
  const double half = 0.5 * std::asin(0.5 / to.norm());
  return {static_cast<int>(std::ceil((bearing - half - scan.angle_min) / scan.angle_increment)),
          static_cast<int>(std::floor((bearing + half - scan.angle_min) / scan.angle_increment))};
}

// The camera's misses of a candidate at `marble` after two sweeps `scan` and three frames.
int cameraMissesWith(const Scan& scan, const Vec2& marble) {
  MarbleFusion fusion;
  for (int t = 0; t < 2; ++t) {
    fusion.addDetections(t, {seen(marble.x(), marble.y())});
    fusion.checkScan(t, scan, Pose2D{});
  }
  for (int f = 0; f < 3; ++f) fusion.checkFrame(kCamera, Pose2D{});
  EXPECT_EQ(fusion.tracks().size(), 1u);
  return fusion.tracks().empty() ? -1 : fusion.tracks()[0].camera_misses;
}

// The sweep tells whether the camera's view of a candidate is clear on the beams within half
// its angular radius of its bearing: one of them returning from in front of it, the first or
// the last, is enough to say nothing (a post in front), and then the camera's misses do not
// count.
TEST(CameraConfirmation, OneBeamInFrontAtEitherEndOfTheSpanHidesIt) {
  const Vec2 marble(4.0, 0.3);
  const Scan open = testing::makeScan({{}, {{marble, 0.49}}}, Pose2D{});
  const auto [first, last] = beamSpan(open, marble);
  ASSERT_GT(last, first + 1);
  for (const int beam : {first, last, -1}) {
    Scan scan = open;
    if (beam >= 0) scan.ranges[static_cast<std::size_t>(beam)] = 2.0f;
    EXPECT_EQ(cameraMissesWith(scan, marble), beam >= 0 ? 0 : 3) << "beam " << beam;
  }
}

// A sweep that ends on the beam just before a candidate's span (a narrower lidar, or
// the span just past its edge) cannot tell whether the view is clear: the camera's misses
// do not count. One beam more, and they do.
TEST(CameraConfirmation, ASweepEndingJustBeforeTheCandidateSaysNothing) {
  const Vec2 marble(4.0, 0.3);
  const Scan open = testing::makeScan({{}, {{marble, 0.49}}}, Pose2D{});
  const int first = beamSpan(open, marble).first;
  for (const int beams : {first, first + 1}) {
    Scan scan = open;
    scan.ranges.resize(static_cast<std::size_t>(beams));  // the sweep's last beam: beams − 1
    EXPECT_EQ(cameraMissesWith(scan, marble), beams == first ? 0 : 3) << beams << " beams";
  }
}

TEST(CameraConfirmation, AConfirmedMarbleStaysConfirmedWhenTheCameraLosesIt) {
  MarbleFusion fusion;
  const Scan arc = testing::makeScan({{}, {{Vec2(4, 0), 0.49}}}, Pose2D{});
  fusion.addDetections(0, {seen(4, 0.1, MarbleSource::kCamera)});  // the frame of tick 0
  fusion.addDetections(0, {seen(4, 0)});                           // its sweep
  fusion.addDetections(1, {seen(4, 0)});
  fusion.checkScan(1, arc, Pose2D{});
  ASSERT_FALSE(fusion.confirmed().empty());
  for (int f = 0; f < 5; ++f) fusion.checkFrame(kCamera, Pose2D{});
  EXPECT_EQ(fusion.confirmed().size(), 1u);
}

TEST(CameraConfirmation, ACameraOnlyTrackIsACandidateUntilTheLidarSeesIt) {
  MarbleFusion fusion;
  // A far marble (or a cone fitted to a sliver): two camera sightings.
  fusion.addDetections(0, {seen(9, 1, MarbleSource::kCamera)});
  fusion.addDetections(1, {seen(9.2, 1, MarbleSource::kCamera)});
  ASSERT_EQ(fusion.published().size(), 1u);
  EXPECT_EQ(fusion.status(fusion.tracks()[0]), TrackStatus::kCandidate);
  EXPECT_NEAR(fusion.tracks()[0].confidence, 0.3 * (1 - std::exp(-2.0 / 3.0)), 1e-12);
  fusion.addDetections(2, {seen(9.1, 1.1)});
  EXPECT_EQ(fusion.status(fusion.tracks()[0]), TrackStatus::kConfirmed);
  EXPECT_NEAR(fusion.tracks()[0].confidence, 1 - std::exp(-1.0), 1e-12);
}

TEST(CameraConfirmation, AFarCameraSightingConfirmsNothing) {
  // A lidar arc at 9 m; the camera sees a marble 0.7 m from it at 9.5 m (its range error
  // there is about 0.5 m): left out, the arc stays a candidate.
  MarbleFusion fusion;
  fusion.addDetections(0, {seen(9, 0)});
  fusion.addDetections(1, {seen(9, 0)});
  fusion.addDetections(2, {{Vec2(9.5, 0.4), MarbleSource::kCamera, 0.5, 9.5}});
  ASSERT_EQ(fusion.tracks().size(), 1u);
  EXPECT_EQ(fusion.tracks()[0].camera_hits, 0);
  EXPECT_EQ(fusion.status(fusion.tracks()[0]), TrackStatus::kCandidate);
  fusion.addDetections(3, {{Vec2(9.1, 0.1), MarbleSource::kCamera, 0.5, 7.5}});  // nearer
  EXPECT_EQ(fusion.status(fusion.tracks()[0]), TrackStatus::kConfirmed);
}

TEST(CameraConfirmation, OffEveryTrackIsAMarble) {
  FusionConfig config;
  config.camera_confirms = false;
  MarbleFusion fusion(config);
  const Scan arc = testing::makeScan({{}, {{Vec2(4, 0), 0.49}}}, Pose2D{});
  for (int t = 0; t < 2; ++t) {
    fusion.addDetections(t, {seen(4, 0)});
    fusion.checkScan(t, arc, Pose2D{});
  }
  for (int f = 0; f < 5; ++f) fusion.checkFrame(kCamera, Pose2D{});
  ASSERT_EQ(fusion.confirmed().size(), 1u);
  EXPECT_NEAR(fusion.confirmed()[0].confidence, 1 - std::exp(-2.0 / 3.0), 1e-12);
}

// The sweep's field of view ends at its last beam: a marble where one beam more would
// point is out of view and kept, whatever lies in memory past the last reading (here a
// hidden "no return", which would look through it); one at the last beam is seen through.
TEST(MarbleFusion, AMarblePastTheLastBeamIsOutOfView) {
  Scan scan = testing::makeScan({}, Pose2D{});
  const std::size_t beams = scan.ranges.size();
  std::vector<float> ranges;
  ranges.reserve(beams + 1);
  ranges.assign(scan.ranges.begin(), scan.ranges.end());
  ranges.push_back(std::numeric_limits<float>::infinity());
  ranges.pop_back();
  scan.ranges = std::move(ranges);
  auto atBeam = [&](double beam, double range) {
    const double bearing = scan.angle_min + beam * scan.angle_increment;
    return at(scan.mount.x() + range * std::cos(bearing),
              scan.mount.y() + range * std::sin(bearing));
  };
  const double last = static_cast<double>(beams) - 1.0;
  MarbleFusion fusion;
  fusion.addDetections(0, {atBeam(last, 2.0), atBeam(last + 1.0, 4.0)});
  ASSERT_EQ(fusion.tracks().size(), 2u);
  const int past = fusion.tracks()[1].id;
  for (int t = 1; t <= fusion.config().drop_misses; ++t) fusion.checkScan(t, scan, Pose2D{});
  ASSERT_EQ(fusion.tracks().size(), 1u);
  EXPECT_EQ(fusion.tracks()[0].id, past);
}

}  // namespace
}  // namespace marblebot::perception
