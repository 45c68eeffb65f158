// Tabular Q-learning on the room MDP, as the seed's section 3.5 gives it (Sutton & Barto's
// off-policy TD control):
//   Q(S, A) ← Q(S, A) + α [R + γ max_a Q(S', a) − Q(S, A)],  Q(terminal, ·) = 0,
// episodes from the start state, actions ε-greedy on Q (ties: the lowest action).
//
// Dense storage, rooms × 2^rooms states × the largest degree, so at most kMaxDenseRooms
// rooms. Draws come from std::mt19937_64 through common/rng.h: same seed, same Q table.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "learning/mdp.h"

namespace marblebot::learning {

struct QParams {
  double alpha = 0.1;
  double epsilon = 0.05;  // the seed's choice (its appendix A.3)
  double initial_q = 0.0;
  std::uint64_t seed = 1;
  long max_steps = 100000;  // per episode: a guard, ε > 0 ends every episode long before
};

struct EpisodeStats {
  double reward = 0.0;             // undiscounted sum over the episode
  double discounted_reward = 0.0;  // from the start
  long steps = 0;                  // moves ("iterations" in the seed's figure 7b)
};

class QLearner {
 public:
  // Throws std::invalid_argument for more than kMaxDenseRooms rooms.
  QLearner(const RoomMdp& mdp, const QParams& params);

  EpisodeStats episode();
  void train(long episodes);

  double q(int room, std::uint32_t visited, int k) const { return q_[slot(room, visited) + k]; }
  // The greedy action (ties: the lowest k).
  int greedy(int room, std::uint32_t visited) const;
  // Q-learning's greedy policy from the start.
  Rollout policy() const;
  long updates() const { return updates_; }
  long episodes() const { return episodes_; }

 private:
  std::size_t slot(int room, std::uint32_t visited) const {
    return (static_cast<std::size_t>(visited) * n_ + static_cast<std::size_t>(room)) * width_;
  }
  double maxQ(std::size_t s, int degree) const;

  const RoomMdp* mdp_;
  QParams params_;
  std::mt19937_64 rng_;
  int n_;
  int width_;
  std::vector<double> q_;
  // Flattened per-room moves, for the inner loop.
  std::vector<int> degree_;
  std::vector<int> to_;        // [room * width + k]
  std::vector<double> cost_;   // [room * width + k]
  std::vector<double> entry_;  // per room
  long updates_ = 0;
  long episodes_ = 0;
};

}  // namespace marblebot::learning
