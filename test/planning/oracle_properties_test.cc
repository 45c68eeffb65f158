// The oracle on drawn maps: its line of sight against the segment sampled finely through its
// own free cells, and its lengths against its paths and the straight line.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "common/rng.h"
#include "planning/oracle.h"
#include "test/planning/small_maps.h"

namespace marblebot::planning {
namespace {

using testing::boxRows;
using testing::fill;
using testing::textMap;

// A 6 × 4 m room (0.1 m cells) with a few random wall blocks.
GridMap drawRoom(std::mt19937_64& rng) {
  auto rows = boxRows(60, 40);
  const int blocks = 2 + static_cast<int>(uniformIndex(rng, 5));
  for (int b = 0; b < blocks; ++b) {
    const int c = 3 + static_cast<int>(uniformIndex(rng, 50)),
              r = 3 + static_cast<int>(uniformIndex(rng, 30));
    fill(rows, c, r, c + 1 + static_cast<int>(uniformIndex(rng, 8)),
         r + 1 + static_cast<int>(uniformIndex(rng, 6)));
  }
  return textMap(rows, 0.1);
}

// The centre of the fine cell p lies in.
Vec2 cellCentre(const Oracle& oracle, const Vec2& p) {
  const double res = oracle.resolution();
  return {(std::floor(p.x() / res) + 0.5) * res, (std::floor(p.y() / res) + 0.5) * res};
}

Vec2 drawPoint(std::mt19937_64& rng) {
  return {uniform(rng, 0.15, 5.85), uniform(rng, 0.15, 3.85)};
}

// The segment's points every 1/20 of a fine cell: one of them not free means no line of
// sight. (The converse is not asserted: a segment can clip a blocked cell's corner between
// two samples, or pass exactly through a corner, which the oracle judges blocked.)
TEST(OracleProperties, ALineOfSightIsASegmentThroughFreeCells) {
  std::mt19937_64 rng(20261224);
  int sights = 0, blocked = 0;
  for (int m = 0; m < 20; ++m) {
    const GridMap map = drawRoom(rng);
    const Oracle oracle(map, {0.2, 2, 0.0});
    for (int k = 0; k < 60; ++k) {
      const Vec2 a = drawPoint(rng), b = drawPoint(rng);
      const int n = static_cast<int>((b - a).norm() / (oracle.resolution() / 20)) + 2;
      bool all_free = true;
      for (int i = 0; i <= n && all_free; ++i)
        all_free = oracle.freeAt(a + (b - a) * (double(i) / n));
      const bool sight = oracle.lineOfSight(a, b);
      SCOPED_TRACE(::testing::Message()
                   << "map " << m << ", " << a.transpose() << " to " << b.transpose());
      if (!all_free) {
        ASSERT_FALSE(sight) << "a sampled point is not free";
      }
      if (sight)
        ++sights;
      else
        ++blocked;
    }
  }
  EXPECT_GT(sights, 200);
  EXPECT_GT(blocked, 200);
}

// A path runs from a to b with a line of sight along each leg, is as long as length()
// says, never shorter than the straight line, and is the straight line when there is a line
// of sight. None exactly when there is no path.
TEST(OracleProperties, LengthsArePathsAndNeverBeatTheStraightLine) {
  std::mt19937_64 rng(20261225);
  int paths = 0, straight = 0, via_centre = 0;
  for (int m = 0; m < 12; ++m) {
    const GridMap map = drawRoom(rng);
    const Oracle oracle(map, {0.2, 2, 0.0});
    for (int k = 0; k < 25; ++k) {
      const Vec2 a = drawPoint(rng), b = drawPoint(rng);
      SCOPED_TRACE(::testing::Message()
                   << "map " << m << ", " << a.transpose() << " to " << b.transpose());
      const auto length = oracle.length(a, b);
      const std::vector<Vec2> path = oracle.path(a, b);
      ASSERT_EQ(length.has_value(), !path.empty());
      if (!length) continue;
      ++paths;
      ASSERT_GE(path.size(), 2u);
      double along = 0.0;
      for (std::size_t i = 1; i < path.size(); ++i) {
        along += (path[i] - path[i - 1]).norm();
        ASSERT_TRUE(oracle.lineOfSight(path[i - 1], path[i]))
            << "leg " << i << " of " << path.size() - 1 << ": " << path[i - 1].transpose() << " to "
            << path[i].transpose();
      }
      ASSERT_NEAR(along, *length, 1e-9);
      ASSERT_GE(*length, (b - a).norm() - 1e-9);
      // Through the centre of b's own cell only when the vertex before cannot see b: the
      // straight leg from it is never longer (the triangle inequality).
      const std::size_t last = path.size() - 1;
      if (last >= 2 && (path[last - 1] - cellCentre(oracle, b)).norm() < 1e-9 &&
          (b - path[last - 1]).norm() > 1e-9) {
        ++via_centre;
        ASSERT_FALSE(oracle.lineOfSight(path[last - 2], b)) << "a detour through b's cell centre";
      }
      if (oracle.lineOfSight(a, b)) {
        ++straight;
        ASSERT_NEAR(*length, (b - a).norm(), 1e-9);
      }
      const auto many = oracle.lengthsFrom(a, {b});
      ASSERT_EQ(many.size(), 1u);
      ASSERT_TRUE(many[0]);
      ASSERT_GE(*many[0], (b - a).norm() - 1e-9);
    }
  }
  EXPECT_GT(paths, 150);
  EXPECT_GT(straight, 30);
  EXPECT_LT(straight, paths);
  std::printf("%d paths, %d straight, %d through the target cell's centre\n", paths, straight,
              via_centre);
}

// The same room laid with its corner elsewhere in the world: every sight and length is the
// one of the same points moved with it (the oracle works in the map's own frame). The
// points and the shift are multiples of 2^-10 m, so moving a point is exact; lengths may
// still differ in the last bits (cell centres are computed from the origin), and then a
// search among equal costs may take another, equally short path: hence 1 mm.
TEST(OracleProperties, AMovedMapGivesTheSameSightsAndLengths) {
  std::mt19937_64 rng(20261226);
  const Vec2 shift(-37.25, 12.875);
  for (int m = 0; m < 4; ++m) {
    const GridMap map = drawRoom(rng);
    std::vector<Cell> cells;
    for (int r = 0; r < map.height(); ++r) {
      for (int c = 0; c < map.width(); ++c) cells.push_back(map.at(Pixel{c, r}));
    }
    const GridMap moved(map.width(), map.height(), map.resolution(), shift, std::move(cells));
    const Oracle here(map, {0.2, 2, 0.0}), there(moved, {0.2, 2, 0.0});
    for (int k = 0; k < 25; ++k) {
      const auto onLattice = [](Vec2 p) { return Vec2((p * 1024.0).array().round() / 1024.0); };
      const Vec2 a = onLattice(drawPoint(rng)), b = onLattice(drawPoint(rng));
      SCOPED_TRACE(::testing::Message()
                   << "map " << m << ", " << a.transpose() << " to " << b.transpose());
      ASSERT_EQ(here.lineOfSight(a, b), there.lineOfSight(a + shift, b + shift));
      ASSERT_EQ(here.freeAt(a), there.freeAt(a + shift));
      const auto l = here.length(a, b), moved_l = there.length(a + shift, b + shift);
      ASSERT_EQ(l.has_value(), moved_l.has_value());
      if (l) {
        ASSERT_NEAR(*l, *moved_l, 1e-3);
      }
    }
  }
}

}  // namespace
}  // namespace marblebot::planning
