// The room graph of each project world against its design (worlds/src/*.layout.yaml and
// docs/worlds.md), path-length sanity, and bad input.
#include "planning/room_graph.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

#include "common/input_error.h"
#include "common/world_layout.h"
#include "test/common/world_fixture.h"
#include "test/planning/room_test_support.h"

namespace marblebot::planning {
namespace {

using testing::kProjectWorlds;
using testing::loadProjectWorld;
using testing::projectPath;
using Edges = std::set<std::pair<int, int>>;

Edges designEdges(const WorldLayout& layout) {
  Edges edges;
  for (const auto& d : layout.doorways) {
    edges.insert({std::min(d.room_a, d.room_b), std::max(d.room_a, d.room_b)});
  }
  return edges;
}

Edges graphEdges(const RoomGraph& g) {
  Edges edges;
  for (const auto& d : g.doorways()) edges.insert({d.room_a, d.room_b});
  return edges;
}

class ProjectRoomGraph : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    world_ = loadProjectWorld(GetParam());
    layout_ =
        parseWorldLayout(projectPath(std::string("worlds/src/") + GetParam() + ".layout.yaml"));
    graph_ = buildRoomGraph(world_);
  }
  World world_;
  WorldLayout layout_;
  RoomGraph graph_;
};

TEST_P(ProjectRoomGraph, RoomsAreTheLabelImagesWithTheirAreas) {
  EXPECT_EQ(graph_.source(), RoomSource::kLabelImage);
  const auto summary = world_.roomSummary();
  ASSERT_EQ(graph_.rooms().size(), layout_.rooms.size());
  ASSERT_EQ(graph_.rooms().size(), summary.size());
  for (std::size_t i = 0; i < summary.size(); ++i) {
    EXPECT_EQ(graph_.rooms()[i].label, summary[i].label);
    EXPECT_NEAR(graph_.rooms()[i].area, summary[i].area, 1e-9);
    EXPECT_NEAR((graph_.rooms()[i].centroid - summary[i].centroid).norm(), 0.0, 1e-9);
  }
}

TEST_P(ProjectRoomGraph, InteriorPointsAreInTheirRoomWellClearOfWalls) {
  for (const auto& room : graph_.rooms()) {
    EXPECT_EQ(world_.roomAt(room.interior), room.label) << "room " << room.label;
    EXPECT_TRUE(world_.isFree(room.interior));
    // Every project room is at least 4 m across: its clearest point is ≥ 1.5 m from walls.
    EXPECT_GE(room.clearance, 1.5) << "room " << room.label;
  }
}

TEST_P(ProjectRoomGraph, DoorwaysAreTheDesignsDoorways) {
  EXPECT_EQ(graphEdges(graph_), designEdges(layout_));
  ASSERT_EQ(graph_.doorways().size(), layout_.doorways.size());
  for (const auto& design : layout_.doorways) {
    const int a = std::min(design.room_a, design.room_b),
              b = std::max(design.room_a, design.room_b);
    const Doorway* found = nullptr;
    for (const auto& d : graph_.doorways()) {
      if (d.room_a == a && d.room_b == b) found = &d;
    }
    ASSERT_NE(found, nullptr) << a << "-" << b;
    // The opening's centre, in world metres (the layout's pixels are the map's).
    const auto& o = design.opening;
    const Vec2 centre = world_.grid.pixelCentre(Pixel{0, 0}) +
                        Vec2((o.col0 + o.col1 - 1) / 2.0 * world_.grid.resolution(),
                             -(o.row0 + o.row1 - 1) / 2.0 * world_.grid.resolution());
    EXPECT_NEAR((found->position - centre).norm(), 0.0, 0.051) << a << "-" << b;
    const int along = design.vertical_wall ? o.height() : o.width();
    EXPECT_NEAR(found->width, along * world_.grid.resolution(), 1e-9) << a << "-" << b;
  }
}

TEST_P(ProjectRoomGraph, PathLengthsAreAMetricNoShorterThanTheStraightLine) {
  const auto& rooms = graph_.rooms();
  const auto& m = graph_.pathLengths();
  ASSERT_EQ(m.size(), rooms.size());
  for (std::size_t i = 0; i < rooms.size(); ++i) {
    EXPECT_EQ(m[i][i], 0.0);
    for (std::size_t j = 0; j < rooms.size(); ++j) {
      ASSERT_TRUE(std::isfinite(m[i][j])) << "every room is reachable: " << i << ", " << j;
      EXPECT_EQ(m[i][j], m[j][i]);
      EXPECT_GE(m[i][j], (rooms[i].interior - rooms[j].interior).norm() - 1e-9);
      for (std::size_t k = 0; k < rooms.size(); ++k) {
        EXPECT_LE(m[i][k], m[i][j] + m[j][k] + 1e-9) << i << " " << j << " " << k;
      }
    }
  }
}

TEST_P(ProjectRoomGraph, NeighbouringRoomsAreNoFartherThanThroughTheirDoorway) {
  // Through the doorway's centre is one free path; the grid may add at most 2.7 %.
  // (Only where both legs are clear of furniture: rooms with obstacles are skipped.)
  std::set<int> furnished;
  for (const auto& obstacle : layout_.obstacles) {
    const Pixel centre{(obstacle.col0 + obstacle.col1) / 2, (obstacle.row0 + obstacle.row1) / 2};
    furnished.insert(world_.rooms.labelAt(Pixel{centre.col, obstacle.row0 - 1}));
  }
  for (const auto& d : graph_.doorways()) {
    if (furnished.count(d.room_a) || furnished.count(d.room_b)) continue;
    const Vec2 a = graph_.room(d.room_a)->interior, b = graph_.room(d.room_b)->interior;
    const double via_door = (a - d.position).norm() + (d.position - b).norm();
    EXPECT_LE(graph_.pathLength(d.room_a, d.room_b), 1.028 * via_door)
        << d.room_a << "-" << d.room_b;
  }
}

TEST_P(ProjectRoomGraph, StartRoomIsTheRoomOfTheRobotStart) {
  EXPECT_EQ(startRoom(graph_, world_.robot_start.position()),
            world_.roomAt(world_.robot_start.position()));
}

// A start off every room (here in the wall west of the robot's start) gets the room of the
// nearest labelled cell: one of the rooms a cell away from it.
TEST_P(ProjectRoomGraph, AStartInAWallGetsTheNearestRoom) {
  const double step = graph_.grid().resolution();
  Vec2 p = world_.robot_start.position();
  while (graph_.roomAt(p) != 0) p.x() -= step;
  std::set<int> near;
  for (const Vec2& d : {Vec2(step, 0), Vec2(-step, 0), Vec2(0, step), Vec2(0, -step)}) {
    if (const int label = graph_.roomAt(p + d); label != 0) near.insert(label);
  }
  ASSERT_FALSE(near.empty());
  EXPECT_TRUE(near.contains(startRoom(graph_, p))) << startRoom(graph_, p);
}

INSTANTIATE_TEST_SUITE_P(Worlds, ProjectRoomGraph, ::testing::ValuesIn(kProjectWorlds));

// The seed's fiveroom topology, spelled out (docs/worlds.md): 1-2, 2-3, 3-4, 3-5 only.
TEST(RoomGraph, FiveroomIsTheSeedsTopology) {
  const RoomGraph g = buildRoomGraph(loadProjectWorld("fiveroom"));
  EXPECT_EQ(g.neighbours(3), (std::vector<int>{2, 4, 5}));
  EXPECT_EQ(g.neighbours(1), (std::vector<int>{2}));
  EXPECT_FALSE(g.adjacent(2, 5));
  EXPECT_FALSE(g.adjacent(1, 3));
  EXPECT_TRUE(g.adjacent(4, 3));
}

TEST(RoomGraph, TwoRoomsThroughADoorway) {
  const auto t = testing::twoRooms(20);
  const RoomGraph g =
      buildRoomGraph(testing::gridFromImage(t.map), t.labels, RoomSource::kLabelImage);
  ASSERT_EQ(g.doorways().size(), 1u);
  EXPECT_NEAR(g.doorways()[0].width, 2.0, 1e-9);
  EXPECT_NEAR(g.doorways()[0].position.x(), 6.2, 1e-9);  // between columns 61 and 62
  EXPECT_NEAR(g.doorways()[0].position.y(), 2.7, 0.051);
  EXPECT_EQ(g.roomAt({1.0, 1.0}), 1);
  EXPECT_EQ(g.roomAt({11.0, 1.0}), 2);
  EXPECT_EQ(g.roomAt({-1.0, 1.0}), 0);
  EXPECT_EQ(g.roomCells(1).size(), static_cast<std::size_t>(g.room(1)->cells));
}

TEST(RoomGraph, ADoorwayTooNarrowForTheRobotMakesTheRoomsUnreachable) {
  const auto t = testing::twoRooms(4);  // 0.4 m: narrower than the robot (2 × 0.27 m)
  const RoomGraph g =
      buildRoomGraph(testing::gridFromImage(t.map), t.labels, RoomSource::kLabelImage);
  EXPECT_TRUE(g.adjacent(1, 2));  // a doorway in the map all the same
  EXPECT_EQ(g.pathLength(1, 2), kUnreachable);
  RoomGraphOptions thin;
  thin.robot_radius = 0.1;
  const RoomGraph g2 =
      buildRoomGraph(testing::gridFromImage(t.map), t.labels, RoomSource::kLabelImage, thin);
  EXPECT_TRUE(std::isfinite(g2.pathLength(1, 2)));
}

TEST(RoomGraph, ACoarseGridIsUpsampledBeforeTheRoomsAreBuilt) {
  const auto t = testing::twoRooms(20);
  cv::Mat coarse_map, coarse_labels;  // 0.5 m/px: the doorway is four cells
  cv::resize(t.map, coarse_map, cv::Size(), 0.2, 0.2, cv::INTER_NEAREST);
  cv::resize(t.labels, coarse_labels, cv::Size(), 0.2, 0.2, cv::INTER_NEAREST);
  const RoomGraph g = buildRoomGraph(testing::gridFromImage(coarse_map, 0.5), coarse_labels,
                                     RoomSource::kLabelImage);
  EXPECT_NEAR(g.grid().resolution(), 0.125, 1e-12);  // factor 4 brings 0.5 under 0.15
  EXPECT_EQ(g.grid().width(), coarse_map.cols * 4);
  EXPECT_EQ(g.rooms().size(), 2u);
}

TEST(RoomGraph, AWorldWithoutLabelsIsSegmented) {
  World world = loadProjectWorld("smallworld");
  world.rooms = RoomMap();
  const RoomGraph g = buildRoomGraph(world);
  EXPECT_EQ(g.source(), RoomSource::kSegmentation);
  EXPECT_EQ(g.rooms().size(), 2u);
  EXPECT_EQ(g.doorways().size(), 1u);
}

TEST(RoomGraphBadInput, LabelsOfAnotherSizeAreRefused) {
  const auto t = testing::twoRooms();
  const cv::Mat small = t.labels(cv::Rect(0, 0, 10, 10));
  EXPECT_THROW(buildRoomGraph(testing::gridFromImage(t.map), small, RoomSource::kLabelImage),
               std::invalid_argument);
  // Off in one dimension only, narrower or shorter: refused for their size, by name.
  for (const cv::Rect part : {cv::Rect(0, 0, t.labels.cols - 1, t.labels.rows),
                              cv::Rect(0, 0, t.labels.cols, t.labels.rows - 1)}) {
    try {
      buildRoomGraph(testing::gridFromImage(t.map), t.labels(part), RoomSource::kLabelImage);
      ADD_FAILURE() << "accepted labels of " << part.width << " x " << part.height;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("room labels are"), std::string::npos) << e.what();
    }
  }
  cv::Mat floating;
  t.labels.convertTo(floating, CV_32F);
  EXPECT_THROW(buildRoomGraph(testing::gridFromImage(t.map), floating, RoomSource::kLabelImage),
               std::invalid_argument);
}

TEST(RoomGraphBadInput, AMapWithoutFreeCellsNamesTheFile) {
  World world;
  world.source = "walls.yaml";
  world.grid = GridMap(10, 10, 0.1, Vec2::Zero(), std::vector<Cell>(100, Cell::kOccupied));
  try {
    buildRoomGraph(world);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    marblebot::testing::expectInputError(e, "walls.yaml", "image", "no free cell");
  }
}

TEST(RoomGraphBadInput, AnUnknownRoomHasNoPathLength) {
  const RoomGraph g = buildRoomGraph(loadProjectWorld("smallworld"));
  EXPECT_THROW(g.pathLength(1, 7), std::out_of_range);
  EXPECT_EQ(g.room(7), nullptr);
  EXPECT_EQ(g.index(0), -1);
  EXPECT_TRUE(g.neighbours(7).empty());
}

}  // namespace
}  // namespace marblebot::planning
