#include "learning/heuristic.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace marblebot::learning {
namespace {

// The index of the move from `room` to its neighbour `to`.
int moveIndex(const RoomMdp& mdp, int room, int to) {
  int best = -1;
  for (int k = 0; k < mdp.degree(room); ++k) {
    if (mdp.neighbour(room, k) == to && (best < 0 || mdp.length(room, k) < mdp.length(room, best)))
      best = k;
  }
  return best;
}

// Walks from `room` to `target` along the shortest path, updating visited, the return
// (with its running discount) and the moves. Returns the room reached.
int walk(const RoomMdp& mdp, int room, int target, std::vector<bool>& visited, double& ret,
         double& discount, Rollout* out) {
  while (room != target) {
    const int hop = mdp.nextHop()[room][target];
    const int k = moveIndex(mdp, room, hop);
    const double r = mdp.reward(room, k, visited);
    ret += discount * r;
    discount *= mdp.gamma();
    if (out) {
      out->undiscounted_return += r;
      out->moves.push_back(mdp.label(hop));
      if (!visited[hop]) out->order.push_back(mdp.label(hop));
    }
    visited[hop] = true;
    room = hop;
  }
  return room;
}

double score(const RoomMdp& mdp, const std::vector<int>& targets) {
  std::vector<bool> visited(mdp.rooms(), false);
  visited[mdp.start()] = true;
  double ret = 0.0, discount = 1.0;
  int room = mdp.start();
  for (int t : targets) {
    if (!visited[t]) room = walk(mdp, room, t, visited, ret, discount, nullptr);
  }
  return ret;
}

}  // namespace

Rollout walkOrder(const RoomMdp& mdp, const std::vector<int>& targets) {
  Rollout out;
  std::vector<bool> visited(mdp.rooms(), false);
  visited[mdp.start()] = true;
  out.order.push_back(mdp.label(mdp.start()));
  double discount = 1.0;
  int room = mdp.start();
  for (int t : targets) {
    if (!visited[t]) room = walk(mdp, room, t, visited, out.discounted_return, discount, &out);
  }
  out.terminated = std::all_of(visited.begin(), visited.end(), [](bool v) { return v; });
  return out;
}

HeuristicResult solveHeuristic(const RoomMdp& mdp) {
  const int n = mdp.rooms();
  // Probability-weighted nearest neighbour.
  std::vector<int> order;
  {
    std::vector<bool> visited(n, false);
    visited[mdp.start()] = true;
    int room = mdp.start();
    double ret = 0.0, discount = 1.0;
    for (;;) {
      int best = -1;
      double best_gain = -std::numeric_limits<double>::infinity();
      for (int t = 0; t < n; ++t) {
        if (visited[t]) continue;
        std::vector<bool> v = visited;
        double gain = 0.0, d = 1.0;
        walk(mdp, room, t, v, gain, d, nullptr);
        // Reward per step of discount spent: near rooms with a high p first.
        const double rate = gain / std::max(1e-9, 1.0 - d);
        if (rate > best_gain) best_gain = rate, best = t;
      }
      if (best < 0) break;
      room = walk(mdp, room, best, visited, ret, discount, nullptr);
      order.push_back(best);
    }
  }
  // The targets are every room in order of first visit (rooms crossed on the way
  // included), so that any reordering still names every room.
  {
    const Rollout greedy = walkOrder(mdp, order);
    order.clear();
    for (std::size_t i = 1; i < greedy.order.size(); ++i)
      order.push_back(mdp.index(greedy.order[i]));
  }
  HeuristicResult result;
  result.greedy_return = score(mdp, order);
  double current = result.greedy_return;
  const int m = static_cast<int>(order.size());
  for (bool improved = true; improved;) {
    improved = false;
    for (int i = 0; i < m && !improved; ++i) {  // 2-opt
      for (int j = i + 1; j < m && !improved; ++j) {
        std::vector<int> candidate = order;
        std::reverse(candidate.begin() + i, candidate.begin() + j + 1);
        const double s = score(mdp, candidate);
        if (s > current + 1e-12) order = candidate, current = s, improved = true;
      }
    }
    // or-opt: move a stretch of one to three rooms elsewhere.
    for (int len = 1; len <= 3 && !improved; ++len) {
      for (int i = 0; i + len <= m && !improved; ++i) {
        for (int j = 0; j + len <= m && !improved; ++j) {
          if (i == j) continue;
          std::vector<int> candidate = order;
          const std::vector<int> stretch(candidate.begin() + i, candidate.begin() + i + len);
          candidate.erase(candidate.begin() + i, candidate.begin() + i + len);
          candidate.insert(candidate.begin() + j, stretch.begin(), stretch.end());
          const double s = score(mdp, candidate);
          if (s > current + 1e-12) order = candidate, current = s, improved = true;
        }
      }
    }
    if (improved) ++result.improvements;
  }
  result.rollout = walkOrder(mdp, order);
  result.targets = std::move(order);
  return result;
}

}  // namespace marblebot::learning
