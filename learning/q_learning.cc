#include "learning/q_learning.h"

#include <stdexcept>

#include "common/rng.h"
#include "learning/rollout.h"

namespace marblebot::learning {

QLearner::QLearner(const RoomMdp& mdp, const QParams& params)
    : mdp_(&mdp), params_(params), rng_(params.seed), n_(mdp.rooms()), width_(mdp.maxDegree()) {
  if (n_ > kMaxDenseRooms) throw std::invalid_argument("Q-learning takes at most 16 rooms");
  if (width_ == 0) width_ = 1;
  q_.assign((static_cast<std::size_t>(mdp.fullMask()) + 1) * n_ * width_, params.initial_q);
  degree_.resize(n_);
  to_.assign(static_cast<std::size_t>(n_) * width_, 0);
  cost_.assign(static_cast<std::size_t>(n_) * width_, 0.0);
  entry_.resize(n_);
  for (int r = 0; r < n_; ++r) {
    degree_[r] = mdp.degree(r);
    entry_[r] = mdp.entryReward(r);
    for (int k = 0; k < degree_[r]; ++k) {
      to_[r * width_ + k] = mdp.neighbour(r, k);
      cost_[r * width_ + k] = mdp.moveCost(r, k);
    }
  }
}

double QLearner::maxQ(std::size_t s, int degree) const {
  double best = q_[s];
  for (int k = 1; k < degree; ++k) best = q_[s + k] > best ? q_[s + k] : best;
  return best;
}

int QLearner::greedy(int room, std::uint32_t visited) const {
  const std::size_t s = slot(room, visited);
  int best = 0;
  for (int k = 1; k < degree_[room]; ++k) {
    if (q_[s + k] > q_[s + best]) best = k;
  }
  return best;
}

EpisodeStats QLearner::episode() {
  EpisodeStats stats;
  const std::uint32_t full = mdp_->fullMask();
  const double alpha = params_.alpha, gamma = mdp_->gamma(), epsilon = params_.epsilon;
  int room = mdp_->start();
  std::uint32_t mask = 1u << room;
  double discount = 1.0;
  while (mask != full && stats.steps < params_.max_steps) {
    const int degree = degree_[room];
    const std::size_t s = slot(room, mask);
    int k;
    if (uniform01(rng_) < epsilon) {
      k = static_cast<int>(uniformIndex(rng_, static_cast<std::uint64_t>(degree)));
    } else {
      k = greedy(room, mask);
    }
    const int to = to_[room * width_ + k];
    const std::uint32_t bit = 1u << to;
    const double r = ((mask & bit) ? 0.0 : entry_[to]) - cost_[room * width_ + k];
    const std::uint32_t next = mask | bit;
    const double target = next == full ? r : r + gamma * maxQ(slot(to, next), degree_[to]);
    q_[s + k] += alpha * (target - q_[s + k]);
    ++updates_;
    stats.reward += r;
    stats.discounted_reward += discount * r;
    discount *= gamma;
    ++stats.steps;
    mask = next;
    room = to;
  }
  ++episodes_;
  return stats;
}

void QLearner::train(long episodes) {
  for (long e = 0; e < episodes; ++e) episode();
}

Rollout QLearner::policy() const {
  return rolloutDense(*mdp_, [this](int room, std::uint32_t mask) { return greedy(room, mask); });
}

}  // namespace marblebot::learning
