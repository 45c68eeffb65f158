// A* on drawn grids against a plain Dijkstra of the same cost model: every path it returns
// runs from the start to the goal through allowed cells by 8-neighbour steps that do not
// squeeze between two forbidden cells, and costs what the cheapest such path costs; it
// returns none exactly when there is none. Starts and goals include the map's corner cells
// (cell 0 among them) and start = goal.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <queue>
#include <random>

#include "common/rng.h"
#include "planning/astar.h"

namespace marblebot::planning {
namespace {

// A map of w × h cells at 0.1 m with walls in random 2 × 2 blocks; no border wall.
GridMap drawMap(std::mt19937_64& rng, int w, int h, double wall_share) {
  std::vector<Cell> cells(static_cast<std::size_t>(w * h), Cell::kFree);
  for (int r = 0; r + 1 < h; r += 2) {
    for (int c = 0; c + 1 < w; c += 2) {
      if (uniform01(rng) >= wall_share) continue;
      for (int dr = 0; dr < 2; ++dr)
        for (int dc = 0; dc < 2; ++dc) cells[(r + dr) * w + c + dc] = Cell::kOccupied;
    }
  }
  return GridMap(w, h, 0.1, Vec2::Zero(), std::move(cells));
}

// The cost model of astar.h, written out: a cell's factor (−1 forbidden), and a step's cost.
struct CostModel {
  const Brushfire& brushfire;
  GridCostConfig config;
  double factor(Pixel p) const {
    if (!brushfire.map().contains(p)) return -1.0;
    const double c = brushfire.at(p);
    if (c < config.robot_radius) return -1.0;
    if (c >= config.comfort) return 1.0;
    return 1.0 + config.weight * (config.comfort - c) / config.comfort;
  }
  // The cost of a step p → q, or −1 when the step is not allowed.
  double step(Pixel p, Pixel q) const {
    const int dc = std::abs(q.col - p.col), dr = std::abs(q.row - p.row);
    if (std::max(dc, dr) != 1 || factor(p) < 0.0 || factor(q) < 0.0) return -1.0;
    const bool diagonal = dc == 1 && dr == 1;
    if (diagonal && (factor({q.col, p.row}) < 0.0 || factor({p.col, q.row}) < 0.0)) return -1.0;
    return (diagonal ? std::sqrt(2.0) : 1.0) * 0.5 * (factor(p) + factor(q));
  }
};

// The cheapest cost from start to goal (infinity when unreachable), by Dijkstra.
double cheapest(const CostModel& model, Pixel start, Pixel goal) {
  const GridMap& map = model.brushfire.map();
  const int w = map.width();
  std::vector<double> d(static_cast<std::size_t>(w * map.height()),
                        std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  if (model.factor(start) < 0.0 || model.factor(goal) < 0.0) return d[0];
  d[start.row * w + start.col] = 0.0;
  queue.push({0.0, start.row * w + start.col});
  while (!queue.empty()) {
    const auto [dist, at] = queue.top();
    queue.pop();
    if (dist > d[at]) continue;
    const Pixel p{at % w, at / w};
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const Pixel q{p.col + dc, p.row + dr};
        const double cost = model.step(p, q);
        if (cost < 0.0) continue;
        const int qi = q.row * w + q.col;
        if (dist + cost < d[qi]) d[qi] = dist + cost, queue.push({dist + cost, qi});
      }
    }
  }
  return d[goal.row * w + goal.col];
}

TEST(AStarProperties, TheCheapestAllowedPathOrNoneWhenThereIsNone) {
  std::mt19937_64 rng(20261224);
  int found = 0, none = 0;
  for (int k = 0; k < 60; ++k) {
    const int w = 16 + static_cast<int>(uniformIndex(rng, 10)),
              h = 12 + static_cast<int>(uniformIndex(rng, 8));
    const GridMap map = drawMap(rng, w, h, uniform(rng, 0.1, 0.4));
    const Brushfire brushfire(map);
    GridCostConfig config;
    config.robot_radius = std::array{0.0, 0.05, 0.12}[uniformIndex(rng, 3)];
    config.comfort = 0.35;
    config.weight = 2.0;
    const CostModel model{brushfire, config};
    std::vector<Pixel> ends = {{0, 0}, {w - 1, 0}, {0, h - 1}, {w - 1, h - 1}};
    for (int j = 0; j < 6; ++j) {
      ends.push_back(
          {static_cast<int>(uniformIndex(rng, w)), static_cast<int>(uniformIndex(rng, h))});
    }
    for (std::size_t a = 0; a < ends.size(); ++a) {
      for (std::size_t b = a; b < ends.size(); b += 3) {
        const Pixel start = ends[a], goal = ends[b];
        SCOPED_TRACE(::testing::Message() << "map " << k << ", (" << start.col << ", " << start.row
                                          << ") to (" << goal.col << ", " << goal.row << ")");
        const std::vector<Pixel> path = gridAStar(brushfire, start, goal, config);
        const double best = cheapest(model, start, goal);
        if (!std::isfinite(best)) {
          ASSERT_TRUE(path.empty());
          ++none;
          continue;
        }
        ASSERT_FALSE(path.empty());
        ++found;
        ASSERT_EQ(path.front(), start);
        ASSERT_EQ(path.back(), goal);
        double cost = 0.0;
        for (std::size_t i = 1; i < path.size(); ++i) {
          const double step = model.step(path[i - 1], path[i]);
          ASSERT_GE(step, 0.0) << "step " << i << " is not allowed";
          cost += step;
        }
        ASSERT_NEAR(cost, best, 1e-9);
      }
    }
  }
  EXPECT_GT(found, 200);
  EXPECT_GT(none, 20);
}

}  // namespace
}  // namespace marblebot::planning
