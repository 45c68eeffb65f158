// Coverage by ray casting and the viewpoints chosen to see a room's free floor.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "common/clearance.h"
#include "common/rng.h"
#include "common/world.h"
#include "planning/coverage.h"
#include "planning/room_graph.h"
#include "planning/viewpoints.h"

namespace marblebot::planning {
namespace {

// 10 × 6 m of floor at 0.1 m, no walls inside; `inner` adds a wall segment at x = 5.
GridMap open(bool inner) {
  const int cols = 100, rows = 60;
  std::vector<Cell> cells(cols * rows, Cell::kFree);
  if (inner) {
    for (int r = 10; r < 60; ++r) cells[static_cast<std::size_t>(r * cols + 50)] = Cell::kOccupied;
  }
  return GridMap(cols, rows, 0.1, Vec2(0, 0), cells);
}

std::vector<int> allFree(const GridMap& g) {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(g.cells().size()); ++i) {
    if (g.cells()[static_cast<std::size_t>(i)] == Cell::kFree) out.push_back(i);
  }
  return out;
}

TEST(Coverage, AnAllRoundLookSeesAnOpenRoomWithinRange) {
  const GridMap g = open(false);
  SeenGrid seen(g);
  seen.lookAround(Vec2(5.0, 3.0), 8.0, 0.01);
  EXPECT_DOUBLE_EQ(seen.coverage(allFree(g)), 1.0);
}

TEST(Coverage, AWallHidesWhatIsBehindIt) {
  const GridMap g = open(true);
  SeenGrid seen(g);
  seen.lookAround(Vec2(2.0, 3.0), 8.0, 0.01);
  EXPECT_TRUE(seen.seen(g.worldToPixel(Vec2(4.0, 3.0)).row * 100 + 40));
  const Pixel behind = g.worldToPixel(Vec2(7.0, 3.0));
  EXPECT_FALSE(seen.seen(behind.row * 100 + behind.col)) << "behind the wall at x = 5";
}

TEST(Coverage, TheLidarSectorLeavesItsBlindSpotBehind) {
  const GridMap g = open(false);
  SeenGrid seen(g);
  seen.look(Pose2D{5.0, 3.0, 0.0}, SensorFootprint{});  // facing east
  const Pixel ahead = g.worldToPixel(Vec2(8.0, 3.0));
  const Pixel behind = g.worldToPixel(Vec2(2.0, 3.0));  // straight behind: in the 100° gap
  EXPECT_TRUE(seen.seen(ahead.row * 100 + ahead.col));
  EXPECT_FALSE(seen.seen(behind.row * 100 + behind.col));
}

// castVisible works out each sample's pixel inline (it runs every tick): it must mark exactly
// the cells that GridMap::worldToPixel gives, the rule it replaced, from anywhere, facing
// anywhere, near the image's edges too (bigworld's map and a small open one).
TEST(Coverage, CastVisibleMarksWhatWorldToPixelGives) {
  const World world = loadWorld(std::string(MARBLEBOT_SOURCE_DIR) + "/worlds/bigworld.yaml");
  for (const GridMap* g : {&world.grid, static_cast<const GridMap*>(nullptr)}) {
    const GridMap small = open(true);
    const GridMap& grid = g ? *g : small;
    std::mt19937_64 rng(7);
    const Vec2 lo = grid.origin(), hi = lo + Vec2(grid.widthMetres(), grid.heightMetres());
    int casts = 0;
    for (int trial = 0; trial < 400 && casts < 60; ++trial) {
      const Vec2 from(uniform(rng, lo.x(), hi.x()), uniform(rng, lo.y(), hi.y()));
      if (!grid.isFree(from)) continue;
      ++casts;
      const double a = uniform(rng, -M_PI, M_PI);
      std::set<int> got, want;
      castVisible(grid, from, a, 4.5379, 8.0, 0.01, [&](int i) { got.insert(i); });
      // The rule before: every sample through worldToPixel, contains and at.
      const Pixel o = grid.worldToPixel(from);
      want.insert(o.row * grid.width() + o.col);
      const int rays = static_cast<int>(std::ceil(4.5379 / 0.01));
      for (int i = 0; i < rays; ++i) {
        const double r = a - 0.5 * 4.5379 + i * 4.5379 / (rays - 1);
        const Vec2 dir(std::cos(r), std::sin(r));
        for (double d = 0.5 * grid.resolution(); d <= 8.0; d += 0.5 * grid.resolution()) {
          const Pixel p = grid.worldToPixel(from + d * dir);
          if (!grid.contains(p) || grid.at(p) != Cell::kFree) break;
          want.insert(p.row * grid.width() + p.col);
        }
      }
      ASSERT_EQ(got, want) << "from (" << from.x() << ", " << from.y() << ") facing " << a;
    }
    EXPECT_GE(casts, 30);
  }
}

// Each candidate's `sees`: the room's cells an all-round cast from it enters, ascending,
// each once (bigworld's rooms: the cast names many cells many times).
TEST(Viewpoints, EachCandidateSeesTheRoomCellsOfItsCastSortedOnce) {
  const World world = loadWorld(std::string(MARBLEBOT_SOURCE_DIR) + "/worlds/bigworld.yaml");
  const RoomGraph rooms = buildRoomGraph(world);
  const cv::Mat clearance = clearanceMetres(rooms.grid());
  const ViewpointConfig config;
  int checked = 0;
  for (const RoomInfo& r : rooms.rooms()) {
    if (r.label % 4 != 1) continue;  // a few rooms keep the test short
    std::vector<std::uint8_t> in_room(rooms.grid().cells().size(), 0);
    for (const Pixel& p : rooms.roomCells(r.label))
      in_room[static_cast<std::size_t>(p.row * rooms.grid().width() + p.col)] = 1;
    const RoomViews views =
        roomViews(rooms.grid(), clearance, r.label, rooms.roomCells(r.label), r.interior, config);
    for (const Viewpoint& v : views.candidates) {
      std::vector<int> want;
      castVisible(rooms.grid(), v.position, 0.0, 2.0 * M_PI, config.range, config.ray_step,
                  [&](int i) {
                    if (in_room[static_cast<std::size_t>(i)]) want.push_back(i);
                  });
      std::sort(want.begin(), want.end());
      want.erase(std::unique(want.begin(), want.end()), want.end());
      ASSERT_EQ(v.sees, want) << "room " << r.label;
      ++checked;
    }
  }
  EXPECT_GT(checked, 20);
}

// The candidates are the room's cells on the lattice of pitch `spacing` anchored at the
// grid's origin (the middle cell of each pitch × pitch block) whose clearance is at least
// min_clearance, in the order of the room's cells; a room with none has its fallback alone.
// Checked on every room of the project worlds, at two spacings, and with a clearance only
// the largest rooms have.
TEST(Viewpoints, TheCandidatesAreTheRoomsClearLatticeCells) {
  int rooms_checked = 0, fallbacks = 0;
  for (const char* name : {"bigworld", "fiveroom"}) {
    const World world = loadWorld(std::string(MARBLEBOT_SOURCE_DIR) + "/worlds/" + name + ".yaml");
    const RoomGraph rooms = buildRoomGraph(world);
    const GridMap& grid = rooms.grid();
    const cv::Mat clearance = clearanceMetres(grid);
    for (const auto& [spacing, min_clearance] : {std::pair{1.5, 0.7}, {0.9, 0.7}, {1.5, 2.5}}) {
      ViewpointConfig config;
      config.spacing = spacing;
      config.min_clearance = min_clearance;
      config.range = 0.5;  // a short cast: this test is about where the candidates are
      const int pitch = static_cast<int>(std::lround(spacing / grid.resolution()));
      for (const RoomInfo& r : rooms.rooms()) {
        const std::vector<Pixel> cells = rooms.roomCells(r.label);
        const RoomViews views = roomViews(grid, clearance, r.label, cells, r.interior, config);
        std::vector<Vec2> want;
        for (const Pixel& p : cells) {
          if (p.col % pitch != pitch / 2 || p.row % pitch != pitch / 2) continue;
          if (clearanceAt(clearance, grid, grid.pixelCentre(p)) < config.min_clearance) continue;
          want.push_back(grid.pixelCentre(p));
        }
        if (want.empty()) want.push_back(r.interior), ++fallbacks;
        ASSERT_EQ(views.candidates.size(), want.size()) << name << " room " << r.label;
        for (std::size_t i = 0; i < want.size(); ++i) {
          EXPECT_EQ(views.candidates[i].position, want[i]) << name << " room " << r.label;
        }
        std::vector<int> indices;
        for (const Pixel& p : cells) indices.push_back(p.row * grid.width() + p.col);
        std::sort(indices.begin(), indices.end());
        EXPECT_EQ(views.cells, indices) << name << " room " << r.label;
        EXPECT_EQ(views.label, r.label);
        ++rooms_checked;
      }
    }
  }
  EXPECT_GT(rooms_checked, 30);
  EXPECT_GT(fallbacks, 2);  // rooms with no lattice cell that clear
}

std::vector<int> indices(int first, int count) {
  std::vector<int> out(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) out[static_cast<std::size_t>(k)] = first + k;
  return out;
}

// The next viewpoint is the one with the most unseen cells per metre from the robot, plus
// 2 m. The robot stands at (8, 3) on the open floor; near is 1 m away and sees 30 unseen
// cells (30 / 3 = 10 a metre), far is 7 m away and sees 60 (60 / 9 = 6.7): near first.
// Measured from the map's origin instead (near 16.2 m, far 10.8 m), far would win.
TEST(Viewpoints, TheNextIsTheMostUnseenCellsPerMetreFromTheRobot) {
  const GridMap grid = open(false);
  SeenGrid seen(grid);
  RoomViews views;
  views.candidates = {{Vec2(7, 3), indices(0, 30)}, {Vec2(1, 3), indices(100, 60)}};
  const Vec2 robot(8, 3);
  EXPECT_EQ(nextViewpointIndex(views, {false, false}, seen, robot, 1), 0);
  EXPECT_EQ(nextViewpointIndex(views, {true, false}, seen, robot, 1), 1) << "near one used";
  EXPECT_EQ(nextViewpointIndex(views, {false, false}, seen, robot, 31), 1) << "near adds too few";
  EXPECT_EQ(nextViewpointIndex(views, {false, false}, seen, robot, 61), -1) << "none adds enough";
  EXPECT_EQ(nextViewpointIndex(views, {false, true}, seen, robot, 31), -1);
  // What is seen already does not count: with 20 of near's cells seen it adds 10 (10 / 3 a
  // metre), and far wins.
  for (int i = 0; i < 20; ++i) seen.markSeen(i);
  EXPECT_EQ(nextViewpointIndex(views, {false, false}, seen, robot, 1), 1);
  // Between equals, the first.
  views.candidates = {{Vec2(8, 4), indices(200, 10)}, {Vec2(8, 2), indices(300, 10)}};
  EXPECT_EQ(nextViewpointIndex(views, {false, false}, seen, robot, 1), 0);
}

// Greedy cover by hand: a room of 40 cells (indices 0..39); A sees 0..19, B 20..29, C 15..35
// (21 cells, 16 of them beyond A). Each step takes the most unseen cells: C's 21 first,
// then A's 15, then B has nothing left, and 36 of 40 are seen. It stops as soon as the
// target is reached, exactly on it too, and when no candidate adds a cell; of candidates
// adding as many, the first.
TEST(Viewpoints, GreedyCoverTakesTheMostUnseenCellsUntilTheTarget) {
  const GridMap grid = open(false);
  RoomViews views;
  views.cells = indices(0, 40);
  views.candidates = {
      {Vec2(1, 1), indices(0, 20)}, {Vec2(2, 2), indices(20, 10)}, {Vec2(3, 3), indices(15, 21)}};
  const SeenGrid none(grid);
  EXPECT_EQ(greedyCover(views, none, 0.525), (std::vector<int>{2})) << "21 of 40: exactly on it";
  EXPECT_EQ(greedyCover(views, none, 0.55), (std::vector<int>{2, 0}));
  EXPECT_EQ(greedyCover(views, none, 0.9), (std::vector<int>{2, 0})) << "36 of 40";
  EXPECT_EQ(greedyCover(views, none, 1.0), (std::vector<int>{2, 0})) << "nothing adds more";
  // What was seen before counts: with 0..29 seen, C adds 6 and reaches 36 alone.
  SeenGrid seen(grid);
  for (int i = 0; i < 30; ++i) seen.markSeen(i);
  EXPECT_EQ(greedyCover(views, seen, 0.75), (std::vector<int>{})) << "30 of 40 already";
  EXPECT_EQ(greedyCover(views, seen, 0.8), (std::vector<int>{2}));
  // A and a C of 20 cells tie at the first step: A, listed first.
  views.candidates[2].sees = indices(15, 20);
  EXPECT_EQ(greedyCover(views, none, 0.5), (std::vector<int>{0}));
}

TEST(Viewpoints, GreedyCoverSeesEveryRoomOfTheProjectWorlds) {
  for (const char* name : {"smallworld", "fiveroom", "bigworld"}) {
    const World world = loadWorld(std::string(MARBLEBOT_SOURCE_DIR) + "/worlds/" + name + ".yaml");
    const RoomGraph rooms = buildRoomGraph(world);
    const cv::Mat clearance = clearanceMetres(rooms.grid());
    for (const RoomInfo& r : rooms.rooms()) {
      const RoomViews views = roomViews(rooms.grid(), clearance, r.label, rooms.roomCells(r.label),
                                        r.interior, ViewpointConfig{});
      SeenGrid none(rooms.grid());
      const std::vector<int> chosen = greedyCover(views, none, 0.95);
      SeenGrid seen(rooms.grid());
      for (int c : chosen)
        seen.lookAround(views.candidates[static_cast<std::size_t>(c)].position, 7.0, 0.01);
      EXPECT_GE(seen.coverage(views.cells), 0.95) << name << " room " << r.label;
      EXPECT_LE(chosen.size(), views.candidates.size());
    }
  }
}

}  // namespace
}  // namespace marblebot::planning
