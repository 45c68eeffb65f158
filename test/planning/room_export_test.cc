// The room graph's CSV and JSON (the learner's graph format of issue 9, plus rooms,
// doorways, adjacency and distances).
#include "planning/room_export.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "test/planning/room_test_support.h"

namespace marblebot::planning {
namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(RoomExport, JsonIsTheLearnersGraphFormatForFiveroom) {
  const World world = testing::loadProjectWorld("fiveroom");
  const RoomGraph g = buildRoomGraph(world);
  const auto j = roomGraphJson(g, world.robot_start.position());
  EXPECT_EQ(j["start"], 3);  // fiveroom starts in room 3
  ASSERT_TRUE(j["p"].is_object());
  double sum = 0.0;
  for (const auto& [label, p] : j["p"].items()) {
    EXPECT_GT(p.get<double>(), 0.0) << label;
    sum += p.get<double>();
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_EQ(j["p"].size(), 5u);
  ASSERT_EQ(j["edges"].size(), 4u);  // 1-2, 2-3, 3-4, 3-5
  for (const auto& e : j["edges"]) {
    ASSERT_EQ(e.size(), 3u);
    const int a = e[0], b = e[1];
    EXPECT_LT(a, b);
    EXPECT_TRUE(g.adjacent(a, b));
    EXPECT_DOUBLE_EQ(e[2].get<double>(), g.pathLength(a, b));
  }
  for (const char* key : {"reward_scale", "dist_factor", "dist_unit", "gamma"}) {
    EXPECT_TRUE(j[key].is_number()) << key;
  }
  EXPECT_EQ(j["source"], "labels");
  EXPECT_EQ(j["rooms"].size(), 5u);
  EXPECT_EQ(j["rooms"][2]["label"], 3);
  EXPECT_EQ(j["rooms"][2]["interior"].size(), 2u);
  EXPECT_EQ(j["doorways"].size(), 4u);
  EXPECT_EQ(j["adjacency"]["3"], (std::vector<int>{2, 4, 5}));
  EXPECT_EQ(j["distances"]["labels"], (std::vector<int>{1, 2, 3, 4, 5}));
  EXPECT_DOUBLE_EQ(j["distances"]["matrix"][0][4].get<double>(), g.pathLength(1, 5));
}

TEST(RoomExport, UnreachableRoomsAreNullInJsonInfInCsvAndHaveNoEdge) {
  const auto t = testing::twoRooms(4);  // too narrow for the robot
  const RoomGraph g =
      buildRoomGraph(testing::gridFromImage(t.map), t.labels, RoomSource::kLabelImage);
  const auto j = roomGraphJson(g, {1.0, 1.0});
  EXPECT_TRUE(j["distances"]["matrix"][0][1].is_null());
  EXPECT_TRUE(j["edges"].empty());
  EXPECT_EQ(j["start"], 1);
  const auto csv = lines(pathLengthsCsv(g));
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(csv[0], "room,1,2");
  EXPECT_EQ(csv[1], "1,0.000,inf");
}

TEST(RoomExport, CsvTablesHaveARowPerRoom) {
  const World world = testing::loadProjectWorld("bigworld");
  const RoomGraph g = buildRoomGraph(world);
  const auto rooms = lines(roomsCsv(g));
  ASSERT_EQ(rooms.size(), 15u);
  EXPECT_EQ(rooms[0],
            "label,area_m2,cells,interior_x,interior_y,clearance_m,centroid_x,centroid_y");
  EXPECT_EQ(rooms[1].rfind("1,259.120,", 0), 0u) << rooms[1];  // docs/worlds.md: 259.12 m²
  const auto matrix = lines(pathLengthsCsv(g));
  ASSERT_EQ(matrix.size(), 15u);
  for (std::size_t i = 1; i < matrix.size(); ++i) {
    EXPECT_EQ(std::count(matrix[i].begin(), matrix[i].end(), ','), 14) << matrix[i];
  }
}

}  // namespace
}  // namespace marblebot::planning
