// The evaluation's scenarios on the project worlds: deterministic, inside the rules they
// promise (clearance, same room, distances, doorways between two rooms).
#include "tools/eval/control_eval_scenarios.h"

#include <gtest/gtest.h>

namespace marblebot::control {
namespace {

World projectWorld(const char* name) {
  return loadWorld(std::string(MARBLEBOT_SOURCE_DIR) + "/worlds/" + name + ".yaml");
}

TEST(EvalScenarios, RoomGoalsAreDeterministicAndKeepTheirPromises) {
  const World world = projectWorld("bigworld");
  const WallDistance walls(world.grid);
  const ScenarioConfig config;
  const auto a = roomScenarios(world, walls, 30, 7, config, 1);
  const auto b = roomScenarios(world, walls, 30, 7, config, 1);
  ASSERT_EQ(a.size(), 30u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].start.x, b[i].start.x);
    EXPECT_EQ(a[i].waypoints.back(), b[i].waypoints.back());
    const Vec2 start = a[i].start.position();
    const Vec2 goal = a[i].waypoints.back();
    EXPECT_NE(a[i].room_from, 1) << "the corridor is skipped";
    EXPECT_EQ(world.roomAt(start), a[i].room_from);
    EXPECT_EQ(world.roomAt(goal), a[i].room_from);
    EXPECT_GE(walls.at(start), config.start_clearance - 0.05);
    EXPECT_GE(walls.at(goal), config.start_clearance - 0.05);
    EXPECT_GE(a[i].straight, config.min_distance);
    EXPECT_LE(a[i].straight, config.max_distance);
  }
}

TEST(EvalScenarios, DoorwaysJoinTwoRoomsBothWays) {
  const World world = projectWorld("bigworld");
  const WallDistance walls(world.grid);
  const auto doors = doorwayScenarios(world, walls, 1);
  EXPECT_GE(doors.size(), 26u) << "13 doorways join bigworld's 14 rooms";
  EXPECT_EQ(doors.size() % 2, 0u);
  for (const auto& s : doors) {
    EXPECT_NE(s.room_from, s.room_to);
    EXPECT_EQ(world.roomAt(s.start.position()), s.room_from);
    EXPECT_EQ(world.roomAt(s.waypoints.back()), s.room_to);
    EXPECT_TRUE(s.line_of_sight) << "straight through the doorway";
  }
}

TEST(EvalScenarios, CorridorRunGoesEndToEnd) {
  const World world = projectWorld("bigworld");
  const WallDistance walls(world.grid);
  const auto runs = corridorScenarios(world, walls, 1);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_GT(runs[0].straight, 50.0) << "the corridor is 68 m long";
  EXPECT_GT(runs[0].waypoints.size(), 10u);
  EXPECT_NEAR((runs[0].start.position() - runs[1].waypoints.back()).norm(), 0.0, 1e-9);
}

}  // namespace
}  // namespace marblebot::control
