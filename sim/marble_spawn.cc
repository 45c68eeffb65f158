#include "sim/marble_spawn.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <stdexcept>
#include <string>

#include "common/clearance.h"
#include "common/marble_capacity.h"
#include "common/rng.h"
#include "common/wall_distance.h"

namespace marblebot::sim {
namespace {

// Attempts per marble before the random draw gives up and the marbles are taken from the
// packing instead (a world near its capacity: random placement jams long before it).
constexpr int kRoomPicks = 20;
constexpr int kAttemptsPerPick = 1000;

struct Pool {
  double weight = 0.0;
  std::vector<Pixel> cells;
};

// The cells a marble centre could lie in: the clearance at a cell centre differs from any
// point of the cell by at most half its diagonal, so cells failing this cannot hold one.
std::vector<Pool> candidatePools(const World& world, const SpawnRules& rules) {
  const GridMap& grid = world.grid;
  const cv::Mat clearance = clearanceMetres(grid);
  const double half_diagonal = 0.5 * std::sqrt(2.0) * grid.resolution();
  const auto& weights = world.marbles.spawn_weights;
  std::map<int, Pool> by_label;
  for (int row = 0; row < grid.height(); ++row) {
    for (int col = 0; col < grid.width(); ++col) {
      if (clearance.at<float>(row, col) <= rules.radius - half_diagonal) continue;
      const Pixel p{col, row};
      if (grid.at(p) != Cell::kFree) continue;
      const int label = weights.empty() ? 0 : world.rooms.labelAt(p);
      if (!weights.empty()) {
        const auto w = weights.find(label);
        if (w == weights.end() || w->second <= 0.0) continue;
        by_label[label].weight = w->second;
      } else {
        by_label[label].weight = 1.0;
      }
      by_label[label].cells.push_back(p);
    }
  }
  std::vector<Pool> pools;
  for (auto& [label, pool] : by_label) pools.push_back(std::move(pool));
  return pools;
}

// `count` marbles at points of the greedy packing (common/marble_capacity.h) in the cells
// that may hold one (rooms with a weight), chosen by a seeded shuffle.
std::vector<SceneMarble> fromPacking(const World& world, const SpawnRules& rules,
                                     std::mt19937_64& rng) {
  MarbleFit fit;
  fit.radius = rules.radius;
  fit.start = world.robot_start.position();
  fit.start_keepout = rules.start_keepout;
  fit.margin = rules.margin;
  std::vector<Vec2> places = packMarbles(world.grid, fit);
  const auto& weights = world.marbles.spawn_weights;
  if (!weights.empty()) {
    std::erase_if(places, [&](const Vec2& p) {
      const auto w = weights.find(world.roomAt(p));
      return w == weights.end() || w->second <= 0.0;
    });
  }
  if (static_cast<int>(places.size()) < rules.count) {
    throw std::runtime_error(std::to_string(rules.count) + " marbles of radius " +
                             std::to_string(rules.radius) + " m do not fit in the free space (" +
                             std::to_string(places.size()) + " fit)");
  }
  for (std::size_t i = places.size() - 1; i > 0; --i) {
    std::swap(places[i], places[uniformIndex(rng, i + 1)]);
  }
  std::vector<SceneMarble> marbles;
  for (int id = 0; id < rules.count; ++id) {
    marbles.push_back({id, places[static_cast<std::size_t>(id)], rules.radius});
  }
  return marbles;
}

std::size_t choosePool(const std::vector<Pool>& pools, std::mt19937_64& rng) {
  double total = 0.0;
  for (const auto& pool : pools) total += pool.weight;
  double pick = uniform01(rng) * total;
  for (std::size_t i = 0; i < pools.size(); ++i) {
    pick -= pools[i].weight;
    if (pick < 0.0) return i;
  }
  return pools.size() - 1;
}

}  // namespace

std::vector<SceneMarble> spawnMarbles(const World& world, const SpawnRules& rules,
                                      std::uint64_t seed) {
  std::vector<SceneMarble> marbles;
  if (rules.count <= 0) return marbles;
  const std::vector<Pool> pools = candidatePools(world, rules);
  if (pools.empty()) {
    throw std::runtime_error("no free space wide enough for a marble of radius " +
                             std::to_string(rules.radius) + " m");
  }
  std::mt19937_64 rng(seed);
  const double res = world.grid.resolution();
  const double wall_gap = rules.radius + rules.margin;
  const double start_gap = rules.radius + rules.start_keepout;
  const double pair_gap = 2.0 * rules.radius + rules.margin;
  auto fits = [&](const Vec2& p) {
    if ((p - world.robot_start.position()).norm() <= start_gap) return false;
    if (distanceToObstacle(world.grid, p, 2.0 * wall_gap) <= wall_gap) return false;
    return std::none_of(marbles.begin(), marbles.end(),
                        [&](const auto& m) { return (m.position - p).norm() <= pair_gap; });
  };
  for (int id = 0; id < rules.count; ++id) {
    bool placed = false;
    // The room first, by weight; then positions in it until one fits. (Re-drawing the
    // room after every misfit would favour rooms where marbles fit easily.)
    for (int pick = 0; pick < kRoomPicks && !placed; ++pick) {
      const Pool& pool = pools[choosePool(pools, rng)];
      for (int attempt = 0; attempt < kAttemptsPerPick && !placed; ++attempt) {
        const Pixel cell = pool.cells[uniformIndex(rng, pool.cells.size())];
        const Vec2 p = world.grid.pixelCentre(cell) +
                       Vec2{uniform(rng, -0.5, 0.5) * res, uniform(rng, -0.5, 0.5) * res};
        if (!fits(p)) continue;
        marbles.push_back({id, p, rules.radius});
        placed = true;
      }
    }
    if (!placed) return fromPacking(world, rules, rng);
  }
  return marbles;
}

}  // namespace marblebot::sim
