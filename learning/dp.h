// Exact dynamic programming on the room MDP: the optimum Q-learning is measured against.
//
// Backward induction over visited sets: a move into an unvisited room leads to a strictly
// larger set, so sets are solved from the full set down (numerically descending masks are
// such an order: a superset of a mask is a larger number). Inside one set the moves
// between visited rooms form cycles, so each set is solved by value iteration
// (Gauss–Seidel sweeps, started from the best exit, a lower bound, so values rise
// monotonically to the fixed point). Only sets that contain the start room are reachable
// and solved.
#pragma once

#include <cstdint>
#include <vector>

#include "learning/mdp.h"

namespace marblebot::learning {

class DpSolution {
 public:
  // Throws std::invalid_argument for more than kMaxDenseRooms rooms.
  explicit DpSolution(const RoomMdp& mdp, double tolerance = 1e-12);

  // V*(room, visited); visited must contain room and the start.
  double value(int room, std::uint32_t visited) const;
  // Q*(room, visited, k) = r + γ V*(next).
  double q(int room, std::uint32_t visited, int k) const;
  int greedy(int room, std::uint32_t visited) const;  // ties: the lowest k
  double startValue() const { return value(mdp_->start(), 1u << mdp_->start()); }
  Rollout policy() const;
  long sweeps() const { return sweeps_; }  // Gauss–Seidel sweeps over all sets

 private:
  const RoomMdp* mdp_;
  std::vector<double> v_;  // [mask * n + room]
  long sweeps_ = 0;
};

}  // namespace marblebot::learning
