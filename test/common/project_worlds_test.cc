// The project's own worlds (worlds/): they load, their images match their layouts, every
// free cell is in a room, all free space is reachable from the start, and the doorway
// graph read off the images is the one each world is meant to have.
#include <gtest/gtest.h>

#include <deque>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <string>
#include <utility>

#include "common/clearance.h"
#include "common/world.h"
#include "common/world_layout.h"

namespace marblebot {
namespace {

using Edge = std::pair<int, int>;  // (smaller label, larger label)
using Graph = std::set<Edge>;

std::string worldsDir() { return std::string(MARBLEBOT_SOURCE_DIR) + "/worlds/"; }

struct Expected {
  std::string name;
  double width_m;
  double height_m;
  int rooms;
  int marbles;
  int start_room;
  Graph doorways;
};

std::ostream& operator<<(std::ostream& out, const Expected& e) { return out << e.name; }

const Expected kBigworld{"bigworld",
                         85.0,
                         56.0,
                         14,
                         20,
                         1,
                         Graph{{1, 3},
                               {2, 3},
                               {1, 4},
                               {1, 5},
                               {5, 6},
                               {6, 8},
                               {1, 7},
                               {7, 8},
                               {1, 13},
                               {1, 9},
                               {1, 10},
                               {10, 11},
                               {1, 12},
                               {1, 14},
                               {12, 14}}};
const Expected kSmallworld{"smallworld", 14.0, 10.0, 2, 2, 1, Graph{{1, 2}}};
const Expected kFiveroom{"fiveroom", 26.0, 20.0, 5, 5, 3, Graph{{1, 2}, {2, 3}, {3, 4}, {3, 5}}};

// Two rooms are adjacent when a free pixel of one 4-neighbours a free pixel of the other.
Graph adjacency(const World& world) {
  Graph graph;
  const auto& g = world.grid;
  for (int row = 0; row < g.height(); ++row) {
    for (int col = 0; col < g.width(); ++col) {
      const Pixel p{col, row};
      if (g.at(p) != Cell::kFree) continue;
      for (const Pixel q : {Pixel{col + 1, row}, Pixel{col, row + 1}}) {
        if (g.at(q) != Cell::kFree) continue;
        const int a = world.rooms.labelAt(p);
        const int b = world.rooms.labelAt(q);
        if (a != b) graph.insert({std::min(a, b), std::max(a, b)});
      }
    }
  }
  return graph;
}

// Free cells reachable from the start by 4-connected steps.
std::size_t reachableFromStart(const World& world) {
  const auto& g = world.grid;
  std::vector<bool> seen(static_cast<std::size_t>(g.width()) * g.height(), false);
  std::deque<Pixel> queue{g.worldToPixel(world.robot_start.position())};
  seen[static_cast<std::size_t>(queue.front().row) * g.width() + queue.front().col] = true;
  std::size_t count = 0;
  while (!queue.empty()) {
    const Pixel p = queue.front();
    queue.pop_front();
    ++count;
    for (const Pixel q : {Pixel{p.col + 1, p.row}, Pixel{p.col - 1, p.row}, Pixel{p.col, p.row + 1},
                          Pixel{p.col, p.row - 1}}) {
      if (g.at(q) != Cell::kFree) continue;
      const std::size_t i = static_cast<std::size_t>(q.row) * g.width() + q.col;
      if (seen[i]) continue;
      seen[i] = true;
      queue.push_back(q);
    }
  }
  return count;
}

bool connected(const Graph& graph, int from, const std::vector<int>& labels) {
  std::set<int> reached{from};
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& [a, b] : graph) {
      if (reached.contains(a) != reached.contains(b)) {
        reached.insert(a);
        reached.insert(b);
        grew = true;
      }
    }
  }
  return reached == std::set<int>(labels.begin(), labels.end());
}

class ProjectWorld : public ::testing::TestWithParam<Expected> {
 protected:
  World load() const { return loadWorld(worldsDir() + GetParam().name + ".yaml"); }
};

TEST_P(ProjectWorld, LoadsWithItsSizeRoomsAndMarbles) {
  const World world = load();
  const Expected& e = GetParam();
  EXPECT_NEAR(world.grid.widthMetres(), e.width_m, 1.0);
  EXPECT_NEAR(world.grid.heightMetres(), e.height_m, 1.0);
  EXPECT_DOUBLE_EQ(world.grid.resolution(), 0.1);
  EXPECT_EQ(world.rooms.labels().size(), static_cast<std::size_t>(e.rooms));
  EXPECT_EQ(world.rooms.labels().front(), 1);
  EXPECT_EQ(world.rooms.labels().back(), e.rooms);
  EXPECT_EQ(world.marbles.count, e.marbles);
  EXPECT_DOUBLE_EQ(world.marbles.radius, 0.5);
  EXPECT_DOUBLE_EQ(world.wall_height, 2.0);
  // The image centre is near the world origin.
  const Vec2 centre =
      world.grid.origin() + 0.5 * Vec2{world.grid.widthMetres(), world.grid.heightMetres()};
  EXPECT_LT(centre.norm(), 1.0);
}

TEST_P(ProjectWorld, EveryFreeCellIsInExactlyOneRoomAndOnlyFreeCellsAre) {
  const World world = load();
  const auto& g = world.grid;
  int unlabelled_free = 0, labelled_wall = 0;
  for (int row = 0; row < g.height(); ++row) {
    for (int col = 0; col < g.width(); ++col) {
      const bool free = g.at(Pixel{col, row}) == Cell::kFree;
      const bool labelled = world.rooms.labelAt(Pixel{col, row}) != 0;
      unlabelled_free += free && !labelled;
      labelled_wall += !free && labelled;
    }
  }
  EXPECT_EQ(unlabelled_free, 0);
  EXPECT_EQ(labelled_wall, 0);
  // Nothing is grey: a cell is free or wall.
  EXPECT_EQ(g.countCells(Cell::kUnknown), 0u);
}

TEST_P(ProjectWorld, DoorwayGraphIsTheIntendedOne) {
  const World world = load();
  const Graph graph = adjacency(world);
  EXPECT_EQ(graph, GetParam().doorways);
  EXPECT_TRUE(connected(graph, GetParam().start_room, world.rooms.labels()));
}

TEST_P(ProjectWorld, AllFreeSpaceIsReachableFromTheStart) {
  const World world = load();
  EXPECT_EQ(reachableFromStart(world), world.grid.countCells(Cell::kFree));
}

TEST_P(ProjectWorld, StartsInTheIntendedRoomWithRoomToTurn) {
  const World world = load();
  EXPECT_EQ(world.roomAt(world.robot_start.position()), GetParam().start_room);
  const cv::Mat clearance = clearanceMetres(world.grid);
  EXPECT_GE(clearanceAt(clearance, world.grid, world.robot_start.position()), 1.5);
}

TEST_P(ProjectWorld, ImagesAreTheOnesItsLayoutDraws) {
  const std::string name = GetParam().name;
  const auto drawn =
      drawWorldLayout(parseWorldLayout(worldsDir() + "src/" + name + ".layout.yaml"));
  const cv::Mat map = cv::imread(worldsDir() + name + ".png", cv::IMREAD_UNCHANGED);
  const cv::Mat rooms = cv::imread(worldsDir() + name + "_rooms.png", cv::IMREAD_UNCHANGED);
  ASSERT_EQ(map.type(), CV_8UC1) << "map is 8-bit grey";
  ASSERT_EQ(rooms.type(), CV_8UC1) << "rooms image is 8-bit grey";
  EXPECT_EQ(cv::countNonZero(map != drawn.map), 0)
      << "stale " << name << ".png: run tools/draw-worlds";
  EXPECT_EQ(cv::countNonZero(rooms != drawn.rooms), 0)
      << "stale " << name << "_rooms.png: run tools/draw-worlds";
}

TEST_P(ProjectWorld, DoorwaysAreWideEnoughForTheFuzzyControllerAndWallsAreTwentyCentimetres) {
  const auto layout = parseWorldLayout(worldsDir() + "src/" + GetParam().name + ".layout.yaml");
  EXPECT_DOUBLE_EQ(layout.resolution, 0.1);
  EXPECT_EQ(layout.half_wall, 1);  // 2 px = 0.2 m
  for (const auto& door : layout.doorways) {
    const int along = door.vertical_wall ? door.opening.height() : door.opening.width();
    EXPECT_GE(along * layout.resolution, 1.6 - 1e-9) << door.room_a << "-" << door.room_b;
    EXPECT_LE(along * layout.resolution, 2.4 + 1e-9) << door.room_a << "-" << door.room_b;
  }
}

INSTANTIATE_TEST_SUITE_P(Worlds, ProjectWorld, ::testing::Values(kBigworld, kSmallworld, kFiveroom),
                         [](const auto& param_info) { return param_info.param.name; });

TEST(ProjectWorlds, BigworldRoomsRangeFromACupboardToAHall) {
  const World world = loadWorld(worldsDir() + "bigworld.yaml");
  double smallest = 1e9, largest = 0;
  for (const auto& room : world.roomSummary()) {
    smallest = std::min(smallest, room.area);
    largest = std::max(largest, room.area);
  }
  EXPECT_LT(smallest, 25.0);
  EXPECT_GT(largest, 250.0);
  // Some rooms are reached only through another room (not from the corridor).
  const Graph graph = adjacency(world);
  int off_corridor = 0;
  for (int label : world.rooms.labels()) {
    if (label != 1 && !graph.contains({1, label})) ++off_corridor;
  }
  EXPECT_GE(off_corridor, 3);
}

TEST(ProjectWorlds, SpawnWeightsCoverEveryRoomAndAreNotUniform) {
  for (const std::string name : {"bigworld", "fiveroom"}) {
    const World world = loadWorld(worldsDir() + name + ".yaml");
    ASSERT_EQ(world.marbles.spawn_weights.size(), world.rooms.labels().size()) << name;
    double lo = 1e9, hi = 0;
    for (const auto& [label, weight] : world.marbles.spawn_weights) {
      lo = std::min(lo, weight);
      hi = std::max(hi, weight);
    }
    EXPECT_GT(hi, 5.0 * lo) << name << ": some rooms much likelier than others";
  }
}

}  // namespace
}  // namespace marblebot
