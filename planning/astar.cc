#include "planning/astar.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "common/grid_steps.h"

namespace marblebot::planning {

namespace {

double octile(Pixel a, Pixel b) {
  const double dx = std::abs(a.col - b.col);
  const double dy = std::abs(a.row - b.row);
  return std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy);
}

}  // namespace

std::vector<Pixel> gridAStar(const Brushfire& brushfire, Pixel start, Pixel goal,
                             const GridCostConfig& config) {
  const GridMap& map = brushfire.map();
  const int w = map.width();
  const auto index = [w](Pixel p) { return static_cast<std::size_t>(p.row) * w + p.col; };
  const auto factor = [&](Pixel p) {
    const double c = brushfire.at(p);
    if (c < config.robot_radius) return -1.0;  // forbidden
    if (c >= config.comfort || config.comfort <= 0.0) return 1.0;
    return 1.0 + config.weight * (config.comfort - c) / config.comfort;
  };
  if (factor(start) < 0.0 || factor(goal) < 0.0) return {};

  const std::size_t n = static_cast<std::size_t>(w) * map.height();
  std::vector<double> g(n, std::numeric_limits<double>::infinity());
  std::vector<std::int32_t> parent(n, -1);
  std::vector<bool> closed(n, false);
  using Entry = std::pair<double, std::int32_t>;  // f, cell index
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  g[index(start)] = 0.0;
  open.emplace(octile(start, goal), static_cast<std::int32_t>(index(start)));
  const std::size_t target = index(goal);
  while (!open.empty()) {
    const auto [f, at] = open.top();
    open.pop();
    if (closed[at]) continue;
    closed[at] = true;
    if (static_cast<std::size_t>(at) == target) break;
    const Pixel p{at % w, at / w};
    const double fp = factor(p);
    for (const GridStep& move : kEightSteps) {
      const Pixel q{p.col + move.dc, p.row + move.dr};
      if (!map.contains(q)) continue;
      const double fq = factor(q);
      if (fq < 0.0) continue;
      // A diagonal step must not squeeze between two forbidden cells.
      if (move.diagonal && (factor({q.col, p.row}) < 0.0 || factor({p.col, q.row}) < 0.0)) continue;
      const std::size_t qi = index(q);
      if (closed[qi]) continue;
      const double step = (move.diagonal ? std::sqrt(2.0) : 1.0) * 0.5 * (fp + fq);
      const double cost = g[at] + step;
      if (cost < g[qi]) {
        g[qi] = cost;
        parent[qi] = at;
        open.emplace(cost + octile(q, goal), static_cast<std::int32_t>(qi));
      }
    }
  }
  if (!closed[target]) return {};
  std::vector<Pixel> cells;
  for (std::int32_t at = static_cast<std::int32_t>(target); at >= 0; at = parent[at]) {
    cells.push_back({at % w, at / w});
  }
  std::reverse(cells.begin(), cells.end());
  return cells;
}

}  // namespace marblebot::planning
