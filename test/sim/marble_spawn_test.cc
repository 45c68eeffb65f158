#include "sim/marble_spawn.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>

#include "common/marble_capacity.h"
#include "common/wall_distance.h"
#include "test/common/world_fixture.h"

namespace marblebot::sim {
namespace {

using marblebot::testing::TempWorldDir;

// Checked independently of the spawner: the disc of each marble (its rim at 72 angles,
// a ring at half the radius, and the centre) lies on free cells, with a hair of margin.
void expectValid(const World& world, const std::vector<SceneMarble>& marbles, double keepout) {
  ASSERT_EQ(static_cast<int>(marbles.size()), world.marbles.count);
  for (std::size_t i = 0; i < marbles.size(); ++i) {
    const auto& m = marbles[i];
    EXPECT_EQ(m.id, static_cast<int>(i));
    EXPECT_DOUBLE_EQ(m.radius, world.marbles.radius);
    ASSERT_TRUE(world.grid.isFree(m.position));
    for (int k = 0; k < 72; ++k) {
      const double a = 2.0 * std::numbers::pi * k / 72.0;
      for (double f : {0.5, 1.0 + 1e-6}) {
        const Vec2 p = m.position + f * m.radius * Vec2{std::cos(a), std::sin(a)};
        ASSERT_TRUE(world.grid.isFree(p))
            << "marble " << m.id << " touches a wall at " << p.x() << "," << p.y();
      }
    }
    EXPECT_GT((m.position - world.robot_start.position()).norm(), m.radius + keepout);
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GT((m.position - marbles[j].position).norm(), 2.0 * m.radius);
    }
  }
}

class MarbleSpawnTest : public TempWorldDir {};

TEST_F(MarbleSpawnTest, ThousandSeedsNeverInOrTouchingAWall) {
  const World world = loadWorld(writeValidWorld());  // 2 marbles r = 0.2, weights 1 : 3
  SpawnRules rules;
  rules.count = 6;
  rules.radius = world.marbles.radius;
  World six = world;
  six.marbles.count = rules.count;
  int right_room = 0;
  for (std::uint64_t seed = 0; seed < 1000; ++seed) {
    const auto marbles = spawnMarbles(six, rules, seed);
    expectValid(six, marbles, rules.start_keepout);
    for (const auto& m : marbles) right_room += world.roomAt(m.position) == 2;
    if (HasFatalFailure()) return;
  }
  // Weights 1 : 3 between two rooms of equal area: about 75 % in room 2.
  const double share = right_room / 6000.0;
  EXPECT_NEAR(share, 0.75, 0.03);
}

TEST_F(MarbleSpawnTest, SameSeedSameMarblesOtherSeedOthers) {
  const World world = loadWorld(writeValidWorld());
  SpawnRules rules;
  rules.count = 2;
  rules.radius = 0.2;
  const auto a = spawnMarbles(world, rules, 42), b = spawnMarbles(world, rules, 42);
  const auto c = spawnMarbles(world, rules, 43);
  ASSERT_EQ(a.size(), 2u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].position.x(), b[i].position.x());
    EXPECT_EQ(a[i].position.y(), b[i].position.y());
  }
  EXPECT_NE(a[0].position.x(), c[0].position.x());
}

TEST_F(MarbleSpawnTest, ThousandSeedsOnTheReferenceBigworld) {
  const std::string path =
      std::string(MARBLEBOT_SHARED_DIR) + "/reference-worlds/bigworld_floor_plan.png";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no reference worlds at " << path;
  const World world = loadWorld(path);
  SpawnRules rules;
  rules.count = world.marbles.count;
  rules.radius = world.marbles.radius;
  for (std::uint64_t seed = 0; seed < 1000; ++seed) {
    expectValid(world, spawnMarbles(world, rules, seed), rules.start_keepout);
    if (HasFatalFailure()) return;
  }
}

TEST_F(MarbleSpawnTest, TooManyMarblesIsAnError) {
  World world = loadWorld(writeValidWorld());
  SpawnRules rules;
  rules.count = 500;
  rules.radius = 0.2;
  EXPECT_THROW(spawnMarbles(world, rules, 1), std::runtime_error);
}

// Clutter has single-cell posts that a rim check at 72 angles could miss: here the whole
// disc is sampled every centimetre and every sample must be free.
void expectDiscsFree(const World& world, const std::vector<SceneMarble>& marbles) {
  for (const auto& m : marbles) {
    for (double dx = -m.radius; dx <= m.radius; dx += 0.01) {
      for (double dy = -m.radius; dy <= m.radius; dy += 0.01) {
        if (dx * dx + dy * dy > m.radius * m.radius) continue;
        ASSERT_TRUE(world.grid.isFree(m.position + Vec2{dx, dy}))
            << "marble " << m.id << " at " << m.position.x() << "," << m.position.y();
      }
    }
  }
}

std::string projectWorld(const std::string& name) {
  return std::string(MARBLEBOT_SOURCE_DIR) + "/worlds/" + name + ".yaml";
}

TEST_F(MarbleSpawnTest, NeverInsideClutter) {
  const World world = loadWorld(projectWorld("cluttered"));
  SpawnRules rules;
  rules.count = world.marbles.count;
  rules.radius = world.marbles.radius;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    const auto marbles = spawnMarbles(world, rules, seed);
    expectValid(world, marbles, rules.start_keepout);
    expectDiscsFree(world, marbles);
    if (HasFatalFailure()) return;
  }
}

TEST_F(MarbleSpawnTest, TheArenaFilledToItsCapacity) {
  // As many as fit: the random draw jams, the packing takes over; one more is refused
  // with the count.
  World world = loadWorld(projectWorld("arena"));
  SpawnRules rules;
  rules.radius = world.marbles.radius;
  rules.count = marbleCapacity(world.grid, marbleFit(world));
  world.marbles.count = rules.count;
  ASSERT_GE(rules.count, 3);
  std::set<std::pair<double, double>> first;
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    const auto marbles = spawnMarbles(world, rules, seed);
    expectValid(world, marbles, rules.start_keepout);
    expectDiscsFree(world, marbles);
    if (HasFatalFailure()) return;
    first.insert({marbles[0].position.x(), marbles[0].position.y()});
  }
  EXPECT_GT(first.size(), 1u);  // seeded, not one fixed layout
  rules.count += 1;
  try {
    spawnMarbles(world, rules, 1);
    FAIL() << "placed " << rules.count << " marbles";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("(" + std::to_string(rules.count - 1) + " fit)"),
              std::string::npos)
        << e.what();
  }
}

// Filled to one room's capacity, the random draw jams and the packing takes over: it too
// places marbles only in rooms with a positive weight (here fiveroom's room 1; the others
// weigh 0).
TEST_F(MarbleSpawnTest, ThePackingKeepsToTheWeightedRooms) {
  World world = loadWorld(projectWorld("fiveroom"));
  for (auto& [label, weight] : world.marbles.spawn_weights) weight = label == 1 ? 1.0 : 0.0;
  int in_room_one = 0;
  for (const Vec2& p : packMarbles(world.grid, marbleFit(world)))
    in_room_one += world.roomAt(p) == 1;
  ASSERT_GE(in_room_one, 3);
  SpawnRules rules;
  rules.radius = world.marbles.radius;
  rules.count = in_room_one;
  world.marbles.count = rules.count;
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    const auto marbles = spawnMarbles(world, rules, seed);
    ASSERT_EQ(static_cast<int>(marbles.size()), rules.count);
    for (const auto& m : marbles) EXPECT_EQ(world.roomAt(m.position), 1) << "seed " << seed;
  }
}

// Weights that leave no room to spawn in (each room weighs 0; the one positive weight
// names a room the map does not have) refuse the spawn rather than put marbles in rooms
// of weight 0.
TEST_F(MarbleSpawnTest, NoRoomOfPositiveWeightRefusesTheSpawn) {
  World world = loadWorld(projectWorld("fiveroom"));
  for (auto& entry : world.marbles.spawn_weights) entry.second = 0.0;
  world.marbles.spawn_weights[99] = 1.0;
  SpawnRules rules;
  rules.radius = world.marbles.radius;
  rules.count = 1;
  EXPECT_THROW(spawnMarbles(world, rules, 1), std::runtime_error);
}

TEST(DistanceToObstacleTest, ExactToTheCellEdge) {
  std::vector<Cell> cells(5 * 5, Cell::kFree);
  cells[2 * 5 + 4] = Cell::kOccupied;  // col 4, row 2: x in [4, 5], y in [2, 3]
  const GridMap grid(5, 5, 1.0, Vec2::Zero(), cells);
  EXPECT_NEAR(distanceToObstacle(grid, {2.5, 2.5}, 3.0), 1.5, 1e-12);
  // Outside the map is wall: the west edge x = 0 is 1.0 away.
  EXPECT_NEAR(distanceToObstacle(grid, {1.0, 2.5}, 3.0), 1.0, 1e-12);
}

// A marble is placed uniformly inside its chosen cell, not at the cell centre or a corner:
// over many marbles the offsets from the cell centre cover both signs on both axes and
// never reach half a cell.
TEST_F(MarbleSpawnTest, PositionsAreSpreadInsideTheirCell) {
  const World world = loadWorld(writeValidWorld());
  SpawnRules rules;
  rules.count = 2;
  rules.radius = 0.2;
  const double res = world.grid.resolution();
  double lo_x = 1, hi_x = -1, lo_y = 1, hi_y = -1;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    for (const auto& m : spawnMarbles(world, rules, seed)) {
      const Vec2 off = m.position - world.grid.pixelCentre(world.grid.worldToPixel(m.position));
      lo_x = std::min(lo_x, off.x() / res), hi_x = std::max(hi_x, off.x() / res);
      lo_y = std::min(lo_y, off.y() / res), hi_y = std::max(hi_y, off.y() / res);
    }
  }
  EXPECT_LT(lo_x, -0.3);
  EXPECT_GT(hi_x, 0.3);
  EXPECT_LT(lo_y, -0.3);
  EXPECT_GT(hi_y, 0.3);
  EXPECT_GE(lo_x, -0.5);
  EXPECT_LE(hi_x, 0.5);
}

}  // namespace
}  // namespace marblebot::sim
