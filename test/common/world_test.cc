#include "common/world.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "test/common/world_fixture.h"

namespace marblebot {
namespace {

using WorldLoading = testing::TempWorldDir;

TEST_F(WorldLoading, ReadsEveryFieldOfTheYaml) {
  const World world = loadWorld(writeValidWorld());
  EXPECT_EQ(world.name, "world");
  EXPECT_EQ(world.grid.width(), 40);
  EXPECT_EQ(world.grid.height(), 20);
  EXPECT_DOUBLE_EQ(world.grid.resolution(), 0.1);
  EXPECT_DOUBLE_EQ(world.wall_height, 1.5);
  EXPECT_DOUBLE_EQ(world.robot_start.x, 0.5);
  EXPECT_EQ(world.marbles.count, 2);
  EXPECT_DOUBLE_EQ(world.marbles.radius, 0.2);
  EXPECT_DOUBLE_EQ(world.marbles.spawn_weights.at(2), 3.0);
  EXPECT_EQ(world.rooms.labels(), (std::vector<int>{1, 2}));
}

TEST_F(WorldLoading, AnswersRoomAndFreeSpaceQueries) {
  const World world = loadWorld(writeValidWorld());
  EXPECT_EQ(world.roomAt({0.5, 1.0}), 1);
  EXPECT_EQ(world.roomAt({3.0, 1.0}), 2);
  EXPECT_EQ(world.roomAt({2.05, 1.0}), 0);  // the dividing wall
  EXPECT_TRUE(world.isFree({0.5, 1.0}));
  EXPECT_FALSE(world.isFree({2.05, 1.0}));
  EXPECT_FALSE(world.isFree({0.05, 1.0}));  // the outer wall
  EXPECT_FALSE(world.isFree({-1.0, 1.0}));  // outside the image
  const auto rooms = world.roomSummary();
  ASSERT_EQ(rooms.size(), 2u);
  // Room 1: columns 1..19, rows 1..18 -> 19 x 18 cells of 0.01 m².
  EXPECT_NEAR(rooms[0].area, 19 * 18 * 0.01, 1e-9);
  EXPECT_NEAR(rooms[0].centroid.x(), 1.05, 1e-9);  // mean column 10, centre at 10.5 cells
  EXPECT_NEAR(rooms[0].centroid.y(), 1.0, 1e-9);
}

// Room lookup at the image's edges: every cell inside, the edge cells included, has its
// label; one cell beyond any edge, or far beyond, is in no room (never a neighbouring
// row's label or a read past the image).
TEST_F(WorldLoading, RoomLookupStopsAtTheImageEdges) {
  writeBoxImage("map.png", 30, 20);
  cv::imwrite(path("rooms.png"), cv::Mat(20, 30, CV_8U, cv::Scalar(3)));  // walls labelled too
  const World world = loadWorld(
      writeText("edges.yaml",
                "image: map.png\nresolution: 0.1\norigin: [-1.0, -2.0, 0.0]\n"
                "rooms: rooms.png\nrobot: {start: [0.5, -1.0, 0]}\nmarbles: {count: 0}\n"));
  // The image spans x in [-1, 2) and y in [-2, 0); cell centres 0.05 m inside the edges.
  for (const Vec2& inside : {Vec2(-0.95, -1.95), Vec2(1.95, -1.95), Vec2(-0.95, -0.05),
                             Vec2(1.95, -0.05), Vec2(0.5, -1.0)}) {
    EXPECT_EQ(world.roomAt(inside), 3) << inside.transpose();
  }
  for (const Vec2& beyond :
       {Vec2(-1.05, -1.0), Vec2(2.05, -1.0), Vec2(0.5, -2.05), Vec2(0.5, 0.05), Vec2(2.05, -1.95),
        Vec2(-1.05, -0.05), Vec2(2.05, 0.05), Vec2(-1.05, -2.05), Vec2(-50.0, -1.0),
        Vec2(0.5, 40.0), Vec2(60.0, -60.0)}) {
    EXPECT_EQ(world.roomAt(beyond), 0) << beyond.transpose();
  }
  // The summary counts free cells only: the labelled wall ring is not room area.
  const auto rooms = world.roomSummary();
  ASSERT_EQ(rooms.size(), 1u);
  EXPECT_EQ(rooms[0].label, 3);
  EXPECT_NEAR(rooms[0].area, 28 * 18 * 0.01, 1e-9);
  EXPECT_NEAR(rooms[0].centroid.x(), 0.5, 1e-9);
  EXPECT_NEAR(rooms[0].centroid.y(), -1.0, 1e-9);
}

TEST_F(WorldLoading, NegateInvertsTheImage) {
  writeBoxImage("map.png", 40, 20);
  cv::Mat inverted = 255 - cv::imread(path("map.png"), cv::IMREAD_GRAYSCALE);
  cv::imwrite(path("inv.png"), inverted);
  const World world =
      loadWorld(writeText("inv.yaml",
                          "image: inv.png\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 1\n"
                          "robot: {start: [1.0, 1.0, 0]}\nmarbles: {count: 0}\n"));
  EXPECT_TRUE(world.isFree({1.0, 1.0}));
  EXPECT_FALSE(world.isFree({0.05, 1.0}));
}

TEST_F(WorldLoading, BareFloorPlanHasItsOriginAtTheImageCentre) {
  writeBoxImage("plan.png", 20, 10);
  const World world = loadFloorPlan(path("plan.png"), 0.5);
  EXPECT_DOUBLE_EQ(world.grid.origin().x(), -5.0);
  EXPECT_DOUBLE_EQ(world.grid.origin().y(), -2.5);
  EXPECT_TRUE(world.isFree({0.0, 0.0}));
  EXPECT_TRUE(world.rooms.empty());
  EXPECT_EQ(world.roomAt({0.0, 0.0}), 0);
}

// The reference worlds of the original course (../shared), when present.
std::string referenceWorld(const std::string& name) {
  return std::string(MARBLEBOT_SHARED_DIR) + "/reference-worlds/" + name;
}

TEST(ReferenceWorlds, BigworldLoadsAtTheCourseScale) {
  const std::string file = referenceWorld("bigworld_floor_plan.png");
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no reference worlds at " << file;
  const World world = loadWorld(file);
  EXPECT_EQ(world.grid.width(), 120);
  EXPECT_EQ(world.grid.height(), 80);
  EXPECT_DOUBLE_EQ(world.grid.resolution(), 0.7056);
  EXPECT_NEAR(world.grid.widthMetres(), 84.7, 0.05);
  EXPECT_NEAR(world.grid.heightMetres(), 56.4, 0.05);
  // Origin at the image centre: pixel (60, 40) has its lower-left corner at (0, 0).
  EXPECT_NEAR(world.grid.pixelCentre({60, 39}).x(), 0.3528, 1e-9);
  EXPECT_NEAR(world.grid.pixelCentre({60, 39}).y(), 0.3528, 1e-9);
  EXPECT_TRUE(world.isFree({0.0, 0.0})) << "the robot starts at the origin";
  const double wall_fraction =
      double(world.grid.countCells(Cell::kOccupied)) / (world.grid.width() * world.grid.height());
  EXPECT_GT(wall_fraction, 0.05);
  EXPECT_LT(wall_fraction, 0.5);
}

TEST(ReferenceWorlds, SmallworldLoads) {
  const std::string file = referenceWorld("smallworld_floor_plan.png");
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no reference worlds at " << file;
  const World world = loadFloorPlan(file, kReferenceResolution);
  EXPECT_EQ(world.grid.width(), 20);
  EXPECT_EQ(world.grid.height(), 15);
  EXPECT_NEAR(world.grid.widthMetres(), 14.1, 0.05);
}

}  // namespace
}  // namespace marblebot
