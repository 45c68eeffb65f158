// The greedy packing (common/marble_capacity.h) on drawn grids against the same greedy
// rule written out plainly: every lattice point in image order, its exact distance to
// every non-free cell's square and to the map's border, to the start and to each marble
// placed before it. The two lists must be the same points in the same order; a limit
// keeps the first marbles of the full list.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "common/marble_capacity.h"
#include "common/rng.h"

namespace marblebot {
namespace {

// w × h cells at `resolution`, origin off the lattice, with a share of walls and of
// unknown cells (both are not free).
GridMap drawGrid(std::mt19937_64& rng, int w, int h, double resolution) {
  std::vector<Cell> cells(static_cast<std::size_t>(w * h), Cell::kFree);
  for (Cell& c : cells) {
    const double x = uniform01(rng);
    if (x < 0.08) c = Cell::kOccupied;
    if (x > 0.97) c = Cell::kUnknown;
  }
  const Vec2 origin(-1.3 + uniform01(rng), 0.7 * uniform01(rng));
  return GridMap(w, h, resolution, origin, std::move(cells));
}

// Exact distance from p (inside the map) to the nearest non-free square or the border.
double plainDistanceToObstacle(const GridMap& grid, const Vec2& p) {
  const Vec2 lo = grid.origin(), hi = lo + Vec2(grid.widthMetres(), grid.heightMetres());
  double best = std::min({p.x() - lo.x(), hi.x() - p.x(), p.y() - lo.y(), hi.y() - p.y()});
  const double half = 0.5 * grid.resolution();
  for (int row = 0; row < grid.height(); ++row) {
    for (int col = 0; col < grid.width(); ++col) {
      if (grid.at(Pixel{col, row}) == Cell::kFree) continue;
      const Vec2 c = grid.pixelCentre(Pixel{col, row});
      const double dx = std::max(0.0, std::abs(p.x() - c.x()) - half);
      const double dy = std::max(0.0, std::abs(p.y() - c.y()) - half);
      best = std::min(best, std::hypot(dx, dy));
    }
  }
  return best;
}

// The greedy rule: lattice points at most 5 cm apart, k × k per cell, rows from the north
// edge, each row west to east.
std::vector<Vec2> plainPacking(const GridMap& grid, const MarbleFit& fit) {
  const double res = grid.resolution();
  const int k = std::max(1, static_cast<int>(std::ceil(res / 0.05 - 1e-9)));
  const double step = res / k;
  const double top = grid.origin().y() + grid.heightMetres();
  std::vector<Vec2> placed;
  for (int r = 0; r < grid.height() * k; ++r) {
    for (int c = 0; c < grid.width() * k; ++c) {
      const Vec2 p(grid.origin().x() + (c + 0.5) * step, top - (r + 0.5) * step);
      if (plainDistanceToObstacle(grid, p) <= fit.radius + fit.margin) continue;
      if ((p - fit.start).norm() <= fit.radius + fit.start_keepout) continue;
      const bool clear = std::all_of(placed.begin(), placed.end(), [&](const Vec2& q) {
        return (p - q).norm() > 2.0 * fit.radius + fit.margin;
      });
      if (clear) placed.push_back(p);
    }
  }
  return placed;
}

TEST(DrawnGrids, ThePackingIsTheGreedyRuleWrittenOut) {
  std::mt19937_64 rng(2412);
  const double resolutions[] = {0.05, 0.1, 0.2, 0.25, 0.5};
  int marbles = 0, non_trivial = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const double res = resolutions[trial % 5];
    const int w = 4 + static_cast<int>(uniform01(rng) * (res > 0.15 ? 10 : 30));
    const int h = 4 + static_cast<int>(uniform01(rng) * (res > 0.15 ? 10 : 30));
    const GridMap grid = drawGrid(rng, w, h, res);
    MarbleFit fit;
    // Every fourth grid has marbles small enough to sit in the lattice's first and last
    // columns, against the map's west and east borders.
    fit.radius = trial % 4 == 0 ? 0.005 + 0.015 * uniform01(rng) : 0.02 + 0.15 * uniform01(rng);
    fit.margin = (trial % 4 == 0 ? 0.002 : 0.02) * uniform01(rng);
    fit.start_keepout = 0.5 * uniform01(rng);
    fit.start = grid.origin() +
                Vec2(uniform01(rng) * grid.widthMetres(), uniform01(rng) * grid.heightMetres());
    const std::vector<Vec2> expected = plainPacking(grid, fit);
    const std::vector<Vec2> packed = packMarbles(grid, fit);
    ASSERT_EQ(packed.size(), expected.size()) << "trial " << trial;
    for (std::size_t i = 0; i < packed.size(); ++i) {
      ASSERT_LT((packed[i] - expected[i]).norm(), 1e-9) << "trial " << trial << ", marble " << i;
    }
    const std::size_t limit = expected.size() / 2;
    const std::vector<Vec2> first = packMarbles(grid, fit, limit);
    ASSERT_EQ(first.size(), limit) << "trial " << trial;
    for (std::size_t i = 0; i < limit; ++i) EXPECT_EQ(first[i], packed[i]) << "trial " << trial;
    EXPECT_EQ(marbleCapacity(grid, fit), static_cast<int>(packed.size()));
    marbles += static_cast<int>(packed.size());
    non_trivial += packed.size() >= 3;
  }
  EXPECT_GT(non_trivial, 30);  // the draw places marbles, not only empty packings
  EXPECT_GT(marbles, 200);
}

}  // namespace
}  // namespace marblebot
