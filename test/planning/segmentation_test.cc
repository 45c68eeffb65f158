// Automatic room segmentation scored against every project world's label image
// (Bormann's per-room recall and precision, target ≥ 90 % each), its room graph against
// the design, the reference bigworld floor plan's room count, and the score itself.
#include "planning/segmentation.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>

#include "common/world_layout.h"
#include "planning/room_graph.h"
#include "test/planning/room_test_support.h"

namespace marblebot::planning {
namespace {

using testing::kProjectWorlds;
using testing::loadProjectWorld;

cv::Mat truthLabels(const World& world) {
  cv::Mat labels(world.grid.height(), world.grid.width(), CV_8U);
  std::copy(world.rooms.data().begin(), world.rooms.data().end(), labels.ptr<std::uint8_t>(0));
  return labels;
}

class ProjectSegmentation : public ::testing::TestWithParam<const char*> {};

TEST_P(ProjectSegmentation, ScoresAtLeastNinetyPercentRecallAndPrecision) {
  const World world = loadProjectWorld(GetParam());
  const Segmentation seg = segmentRooms(world.grid);
  const SegmentationScore score = scoreSegmentation(seg.labels, truthLabels(world));
  EXPECT_GE(score.mean_recall, 0.90);
  EXPECT_GE(score.mean_precision, 0.90);
  EXPECT_EQ(score.segments, score.true_rooms);
  EXPECT_EQ(seg.rooms, score.segments);
  // No true room is lost in a neighbour, no segment straddles two rooms.
  for (const auto& e : score.recall) EXPECT_GE(e.value, 0.8) << "room " << e.label;
  for (const auto& e : score.precision) EXPECT_GE(e.value, 0.8) << "segment " << e.label;
}

TEST_P(ProjectSegmentation, TheSegmentedGraphHasTheDesignsDoorways) {
  World world = loadProjectWorld(GetParam());
  const WorldLayout layout = parseWorldLayout(
      testing::projectPath(std::string("worlds/src/") + GetParam() + ".layout.yaml"));
  const cv::Mat truth = truthLabels(world);
  RoomGraphOptions options;
  options.segment = true;
  const RoomGraph g = buildRoomGraph(world, options);
  ASSERT_EQ(g.source(), RoomSource::kSegmentation);
  // Name each segment after the true room it overlaps most.
  const SegmentationScore score = scoreSegmentation(g.labels(), truth);
  std::map<int, int> room_of;
  for (const auto& e : score.precision) room_of[e.label] = e.best_match;
  std::set<std::pair<int, int>> found, design;
  for (const auto& d : g.doorways()) {
    const int a = room_of[d.room_a], b = room_of[d.room_b];
    found.insert({std::min(a, b), std::max(a, b)});
  }
  for (const auto& d : layout.doorways) {
    design.insert({std::min(d.room_a, d.room_b), std::max(d.room_a, d.room_b)});
  }
  EXPECT_EQ(found, design);
}

INSTANTIATE_TEST_SUITE_P(Worlds, ProjectSegmentation, ::testing::ValuesIn(kProjectWorlds));

TEST(Segmentation, TheReferenceBigworldFloorPlanHasFourteenRooms) {
  const std::string plan =
      std::string(MARBLEBOT_SHARED_DIR) + "/reference-worlds/bigworld_floor_plan.png";
  if (!std::filesystem::exists(plan)) GTEST_SKIP() << "no reference worlds at " << plan;
  const World world = loadWorld(plan);
  ASSERT_TRUE(world.rooms.empty());
  const RoomGraph g = buildRoomGraph(world);
  EXPECT_EQ(g.source(), RoomSource::kSegmentation);
  EXPECT_EQ(g.rooms().size(), 14u);  // the seed's 14 natural rooms
  for (const auto& room : g.rooms()) {
    EXPECT_GE(room.area, 100.0) << "room " << room.label;  // no slivers
    EXPECT_FALSE(g.neighbours(room.label).empty()) << "room " << room.label;
  }
  const int start = startRoom(g, world.robot_start.position());
  ASSERT_NE(start, 0);
  for (const auto& room : g.rooms()) {
    EXPECT_TRUE(std::isfinite(g.pathLength(start, room.label))) << "room " << room.label;
  }
}

TEST(Segmentation, TwoRoomsAndADoorway) {
  const auto t = testing::twoRooms(20);
  const Segmentation seg = segmentRooms(testing::gridFromImage(t.map));
  EXPECT_EQ(seg.rooms, 2);
  const auto score = scoreSegmentation(seg.labels, t.labels);
  EXPECT_GE(score.mean_recall, 0.98);
  EXPECT_GE(score.mean_precision, 0.98);
  // The doorway (2 m) has 0.95 m clearance: the winning threshold is at least that (seeds
  // are the cells beyond it).
  EXPECT_GE(seg.threshold, 0.95 - 1e-6);
  // Of the sweep's thresholds, the lowest that counts as many seeds as any: each threshold
  // segmented alone gives its count.
  SegmentationParams params;
  int most = 0, at_most = 0;
  double lowest = -1.0;
  for (double th = params.min_threshold; th <= params.max_threshold + 1e-9; th += 0.25) {
    SegmentationParams one = params;
    one.min_threshold = one.max_threshold = th;
    const int seeds = segmentRooms(testing::gridFromImage(t.map), one).seeds;
    if (seeds > most) most = seeds, lowest = th, at_most = 0;
    at_most += seeds == most;
  }
  ASSERT_GE(at_most, 2) << "a tie among thresholds";
  params.threshold_step = 0.25;
  const Segmentation swept = segmentRooms(testing::gridFromImage(t.map), params);
  EXPECT_EQ(swept.seeds, most);
  EXPECT_NEAR(swept.threshold, lowest, 1e-9);
}

// A seed counts as a room when its area lies in [min_seed_area, max_seed_area], both bounds
// included. On 0.5 m cells (0.25 m², exact in binary) one room's seed at one threshold has
// an area known to the bit; on it either bound keeps the seed, a hair past it drops it.
TEST(Segmentation, ASeedOfExactlyTheBoundingAreasCounts) {
  cv::Mat map(14, 20, CV_8U, cv::Scalar(0));
  map(cv::Rect(1, 1, 18, 12)).setTo(255);  // a 9 × 6 m room
  const GridMap grid = testing::gridFromImage(map, 0.5);
  SegmentationParams params;
  params.min_threshold = params.max_threshold = 1.5;
  params.min_seed_area = 0.0;
  params.min_room_area = 0.0;
  const Segmentation wide = segmentRooms(grid, params);
  ASSERT_EQ(wide.seeds, 1);
  const double area = 0.25 * cv::countNonZero(wide.seed_labels);
  ASSERT_GT(area, 1.0);
  const auto seeds = [&](double min_area, double max_area) {
    SegmentationParams p = params;
    p.min_seed_area = min_area;
    p.max_seed_area = max_area;
    return segmentRooms(grid, p).seeds;
  };
  EXPECT_EQ(seeds(area, 1000.0), 1);
  EXPECT_EQ(seeds(area + 0.01, 1000.0), 0);
  EXPECT_EQ(seeds(0.0, area), 1);
  EXPECT_EQ(seeds(0.0, area - 0.01), 0);
}

TEST(Segmentation, APillarDoesNotSplitItsRoom) {
  // A 16 x 6 m hall with a 1 m pillar in its middle, and a 6 x 6 m room east of it. The
  // gaps beside the pillar (2.5 m) are wider than the doorway (2 m) but narrower than the
  // hall's halves: seen as wall, the pillar splits the hall in two.
  cv::Mat map(64, 226, CV_8U, cv::Scalar(0));
  map(cv::Rect(2, 2, 160, 60)).setTo(255);
  map(cv::Rect(164, 2, 60, 60)).setTo(255);
  map(cv::Rect(162, 22, 2, 20)).setTo(255);  // the doorway
  map(cv::Rect(77, 27, 10, 10)).setTo(0);    // the pillar
  SegmentationParams params;
  EXPECT_EQ(segmentRooms(testing::gridFromImage(map), params).rooms, 2);
  params.max_furniture_area = 0.0;
  EXPECT_EQ(segmentRooms(testing::gridFromImage(map), params).rooms, 3);
}

TEST(Segmentation, AMapWithNoRoomGivesNoSegments) {
  cv::Mat narrow(20, 100, CV_8U, cv::Scalar(0));
  narrow(cv::Rect(1, 9, 98, 3)).setTo(255);  // a 0.3 m slot: nowhere 0.5 m clear
  const Segmentation seg = segmentRooms(testing::gridFromImage(narrow));
  EXPECT_EQ(seg.rooms, 0);
  EXPECT_EQ(cv::countNonZero(seg.labels), 0);
  EXPECT_EQ(seg.labels.size(), narrow.size());
}

TEST(SegmentationScore, BormannsPerRoomRecallAndPrecision) {
  // Truth: left half room 1, right half room 2. Segments: 1 covers all of room 1 and a
  // quarter of room 2's width; 2 the rest.
  cv::Mat truth(10, 40, CV_32S, cv::Scalar(1)), seg(10, 40, CV_32S, cv::Scalar(1));
  truth(cv::Rect(20, 0, 20, 10)).setTo(2);
  seg(cv::Rect(25, 0, 15, 10)).setTo(2);
  const auto s = scoreSegmentation(seg, truth);
  ASSERT_EQ(s.recall.size(), 2u);
  EXPECT_DOUBLE_EQ(s.recall[0].value, 1.0);     // room 1 all in segment 1
  EXPECT_DOUBLE_EQ(s.recall[1].value, 0.75);    // room 2: 15 of 20 columns in segment 2
  EXPECT_DOUBLE_EQ(s.precision[0].value, 0.8);  // segment 1: 20 of 25 columns room 1
  EXPECT_DOUBLE_EQ(s.precision[1].value, 1.0);
  EXPECT_DOUBLE_EQ(s.mean_recall, 0.875);
  EXPECT_DOUBLE_EQ(s.mean_precision, 0.9);
  EXPECT_EQ(s.recall[1].best_match, 2);
  // Label 0 is no room on either side.
  cv::Mat walls = truth.clone();
  walls.col(0).setTo(0);
  EXPECT_EQ(scoreSegmentation(seg, walls).true_rooms, 2);
  // A room split evenly between two segments matches the lower label.
  cv::Mat halves(10, 40, CV_32S, cv::Scalar(4));
  halves(cv::Rect(0, 0, 20, 10)).setTo(3);
  const auto even = scoreSegmentation(halves, cv::Mat(10, 40, CV_32S, cv::Scalar(1)));
  EXPECT_EQ(even.recall[0].best_match, 3);
  EXPECT_DOUBLE_EQ(even.recall[0].value, 0.5);
}

TEST(SegmentationScore, ImagesOfDifferentSizesOrTypesAreRefused) {
  EXPECT_THROW(
      scoreSegmentation(cv::Mat(5, 5, CV_32S, cv::Scalar(1)), cv::Mat(5, 6, CV_32S, cv::Scalar(1))),
      std::invalid_argument);
  EXPECT_THROW(
      scoreSegmentation(cv::Mat(5, 5, CV_32F, cv::Scalar(1)), cv::Mat(5, 5, CV_32S, cv::Scalar(1))),
      std::invalid_argument);
}

}  // namespace
}  // namespace marblebot::planning
