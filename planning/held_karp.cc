#include "planning/held_karp.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace marblebot::planning {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

double orderLength(const std::vector<std::vector<double>>& dist, const std::vector<int>& order) {
  double length = 0.0;
  int at = 0;
  for (int next : order) {
    length += dist[at][next];
    at = next;
  }
  return length;
}
}  // namespace

Tour heldKarp(const std::vector<std::vector<double>>& dist) {
  const int n = static_cast<int>(dist.size()) - 1;  // nodes to visit: 1..n
  if (n > kHeldKarpMaxNodes) {
    throw std::invalid_argument("heldKarp: " + std::to_string(n) + " nodes, at most " +
                                std::to_string(kHeldKarpMaxNodes));
  }
  Tour tour;
  if (n <= 0) return tour;
  const std::size_t subsets = std::size_t{1} << n;
  // cost[S·n + j]: the shortest path from the start through exactly the set S, ending at
  // node j+1 ∈ S. Floats halve the memory at 20 nodes; lengths stay within 1e-7 relative.
  std::vector<float> cost(subsets * n, std::numeric_limits<float>::infinity());
  std::vector<std::uint8_t> prev(subsets * n, 0);
  for (int j = 0; j < n; ++j)
    cost[(std::size_t{1} << j) * n + j] = static_cast<float>(dist[0][j + 1]);
  for (std::size_t set = 1; set < subsets; ++set) {
    for (int j = 0; j < n; ++j) {
      if (!(set >> j & 1)) continue;
      const float here = cost[set * n + j];
      if (here == std::numeric_limits<float>::infinity()) continue;
      for (int k = 0; k < n; ++k) {
        if (set >> k & 1) continue;
        const std::size_t next = set | (std::size_t{1} << k);
        const float c = here + static_cast<float>(dist[j + 1][k + 1]);
        if (c < cost[next * n + k]) {
          cost[next * n + k] = c;
          prev[next * n + k] = static_cast<std::uint8_t>(j);
        }
      }
    }
  }
  const std::size_t all = subsets - 1;
  int last = 0;
  for (int j = 1; j < n; ++j) {
    if (cost[all * n + j] < cost[all * n + last]) last = j;
  }
  if (cost[all * n + last] == std::numeric_limits<float>::infinity()) {
    tour.length = kInf;
    return tour;
  }
  std::size_t set = all;
  for (int j = last;;) {
    tour.order.push_back(j + 1);
    const std::size_t before = set & ~(std::size_t{1} << j);
    if (before == 0) break;
    const int p = prev[set * n + j];
    set = before;
    j = p;
  }
  std::reverse(tour.order.begin(), tour.order.end());
  tour.length = orderLength(dist, tour.order);  // in double, on the chosen order
  return tour;
}

Tour bruteForceTour(const std::vector<std::vector<double>>& dist) {
  std::vector<int> order(dist.size() - 1);
  std::iota(order.begin(), order.end(), 1);
  Tour best;
  best.length = kInf;
  do {
    const double length = orderLength(dist, order);
    if (length < best.length) {
      best.length = length;
      best.order = order;
    }
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

OracleTour oracleTour(const Oracle& oracle, const Vec2& start, const std::vector<Vec2>& marbles,
                      double top_speed) {
  std::vector<Vec2> nodes{start};
  nodes.insert(nodes.end(), marbles.begin(), marbles.end());
  OracleTour out;
  out.dist.assign(nodes.size(), std::vector<double>(nodes.size(), 0.0));
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const auto lengths = oracle.lengthsFrom(nodes[i], nodes);
    for (std::size_t j = 0; j < nodes.size(); ++j) {
      out.dist[i][j] = i == j ? 0.0 : lengths[j].value_or(kInf);
    }
  }
  out.tour = heldKarp(out.dist);
  out.time = out.tour.length / top_speed;
  return out;
}

}  // namespace marblebot::planning
