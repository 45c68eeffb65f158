#include "learning/dp.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "learning/rollout.h"

namespace marblebot::learning {

DpSolution::DpSolution(const RoomMdp& mdp, double tolerance) : mdp_(&mdp) {
  const int n = mdp.rooms();
  if (n > kMaxDenseRooms) throw std::invalid_argument("DP takes at most 16 rooms");
  const std::uint32_t full = mdp.fullMask(), start_bit = 1u << mdp.start();
  const double gamma = mdp.gamma(), lowest = -std::numeric_limits<double>::infinity();
  v_.assign(static_cast<std::size_t>(full + 1) * n, 0.0);
  std::vector<double> exit(n);
  for (std::int64_t m = full - 1; m >= 0; --m) {
    const auto mask = static_cast<std::uint32_t>(m);
    if (!(mask & start_bit)) continue;
    double* v = &v_[static_cast<std::size_t>(mask) * n];
    // The best move out of the set, from each of its rooms.
    for (int r = 0; r < n; ++r) {
      exit[r] = lowest;
      if (!((mask >> r) & 1u)) continue;
      for (int k = 0; k < mdp.degree(r); ++k) {
        const int to = mdp.neighbour(r, k);
        if ((mask >> to) & 1u) continue;
        const std::uint32_t next = mask | (1u << to);
        const double future = next == full ? 0.0 : v_[static_cast<std::size_t>(next) * n + to];
        exit[r] = std::max(exit[r], mdp.entryReward(to) - mdp.moveCost(r, k) + gamma * future);
      }
      v[r] = exit[r];
    }
    // Value iteration over the moves inside the set.
    for (int sweep = 0; sweep < 100000; ++sweep) {
      ++sweeps_;
      double change = 0.0;
      for (int r = 0; r < n; ++r) {
        if (!((mask >> r) & 1u)) continue;
        double best = exit[r];
        for (int k = 0; k < mdp.degree(r); ++k) {
          const int to = mdp.neighbour(r, k);
          if ((mask >> to) & 1u) best = std::max(best, gamma * v[to] - mdp.moveCost(r, k));
        }
        if (best > v[r]) {
          change = std::max(change, std::isfinite(v[r]) ? best - v[r] : INFINITY);
          v[r] = best;
        }
      }
      if (change <= tolerance) break;
    }
  }
}

double DpSolution::value(int room, std::uint32_t visited) const {
  if (visited == mdp_->fullMask()) return 0.0;
  return v_[static_cast<std::size_t>(visited) * mdp_->rooms() + room];
}

double DpSolution::q(int room, std::uint32_t visited, int k) const {
  const int to = mdp_->neighbour(room, k);
  return mdp_->reward(room, k, visited) + mdp_->gamma() * value(to, visited | (1u << to));
}

int DpSolution::greedy(int room, std::uint32_t visited) const {
  int best = 0;
  for (int k = 1; k < mdp_->degree(room); ++k) {
    if (q(room, visited, k) > q(room, visited, best) + 1e-12) best = k;
  }
  return best;
}

Rollout DpSolution::policy() const {
  return rolloutDense(*mdp_, [this](int room, std::uint32_t mask) { return greedy(room, mask); });
}

}  // namespace marblebot::learning
