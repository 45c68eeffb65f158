// The generated test worlds (common/cluttered_map.h) and the committed ones.
#include "common/cluttered_map.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/world.h"

namespace marblebot {
namespace {

std::string worlds() { return std::string(MARBLEBOT_SOURCE_DIR) + "/worlds/"; }

bool same(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(a != b) == 0;
}

TEST(ClutteredMap, SameSeedSameMapOtherSeedAnother) {
  ClutteredMapParams p;
  p.width = 500;
  p.height = 400;
  const GeneratedMap a = makeClutteredMap(p), b = makeClutteredMap(p);
  EXPECT_TRUE(same(a.image, b.image));
  p.seed = 2;
  EXPECT_FALSE(same(a.image, makeClutteredMap(p).image));
  EXPECT_TRUE(a.reachable);
  EXPECT_GT(a.furniture, 5);
}

// The committed world is what `tools/make-cluttered-world` makes: seed 1 at the default
// parameters, pixel for pixel (the generator promises the same image on any platform). Any
// change to the generator that changes it must come with the regenerated world. About 6 s
// of CPU.
TEST(ClutteredMap, RegeneratingSeedOneGivesTheCommittedWorld) {
  const cv::Mat committed = cv::imread(worlds() + "cluttered.png", cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(committed.empty());
  const GeneratedMap generated = makeClutteredMap(ClutteredMapParams{});
  EXPECT_TRUE(same(generated.image, committed))
      << "worlds/cluttered.png is not seed 1's map: run tools/make-cluttered-world";
}

TEST(ClutteredMap, TheCommittedWorldIsLargeUnlabelledAndEveryMarblePlaceIsReachable) {
  const cv::Mat committed = cv::imread(worlds() + "cluttered.png", cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(committed.empty());
  const World world = loadWorld(worlds() + "cluttered.yaml");
  EXPECT_GE(world.grid.width(), 1000);
  EXPECT_GE(world.grid.height(), 1000);
  EXPECT_DOUBLE_EQ(world.grid.resolution(), 0.05);
  EXPECT_TRUE(world.rooms.empty());  // the planner segments it
  EXPECT_GT(world.grid.countCells(Cell::kUnknown), 0u);
  EXPECT_GT(world.grid.countCells(Cell::kOccupied), 50000u);
  const Pixel start = world.grid.worldToPixel(world.robot_start.position());
  EXPECT_TRUE(marblePlacesReachable(committed, 0.05, {start.col, start.row}, 0.3, 0.5));
}

TEST(ClutteredMap, ACutOffPlaceIsFound) {
  // Fence the start in: the marble places beyond the fence are cut off.
  cv::Mat image(200, 200, CV_8U, cv::Scalar(kSlamFree));
  cv::rectangle(image, cv::Rect(0, 0, 200, 200), cv::Scalar(kSlamOccupied), 2);
  EXPECT_TRUE(marblePlacesReachable(image, 0.05, {20, 20}, 0.3, 0.5));
  cv::line(image, {100, 0}, {100, 199}, cv::Scalar(kSlamOccupied), 1);
  EXPECT_FALSE(marblePlacesReachable(image, 0.05, {20, 20}, 0.3, 0.5));
  // A gap of 0.5 m is too narrow for the robot's 0.3 m clearance; 0.8 m is not.
  cv::line(image, {100, 90}, {100, 99}, cv::Scalar(kSlamFree), 1);
  EXPECT_FALSE(marblePlacesReachable(image, 0.05, {20, 20}, 0.3, 0.5));
  cv::line(image, {100, 84}, {100, 99}, cv::Scalar(kSlamFree), 1);
  EXPECT_TRUE(marblePlacesReachable(image, 0.05, {20, 20}, 0.3, 0.5));
}

TEST(ClutteredMap, TheArenaIsFourByThreeMetresInside) {
  const GeneratedMap arena = makeArena();
  EXPECT_EQ(arena.image.cols, 84);
  EXPECT_EQ(arena.image.rows, 64);
  EXPECT_EQ(cv::countNonZero(arena.image == kSlamFree), 80 * 60);
  const cv::Mat committed = cv::imread(worlds() + "arena.png", cv::IMREAD_UNCHANGED);
  EXPECT_TRUE(same(committed, arena.image)) << "stale: run tools/make-cluttered-world";
}

}  // namespace
}  // namespace marblebot
