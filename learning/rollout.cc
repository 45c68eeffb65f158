#include "learning/rollout.h"

#include <cmath>
#include <map>

namespace marblebot::learning {

Rollout rolloutDense(const RoomMdp& mdp, const DenseChooser& choose) {
  Rollout out;
  std::uint32_t mask = 1u << mdp.start();
  int room = mdp.start();
  out.order.push_back(mdp.label(room));
  std::map<std::uint64_t, int> seen;  // state -> step at which it was entered
  std::vector<double> rewards;
  const double gamma = mdp.gamma();
  while (mask != mdp.fullMask()) {
    const std::uint64_t state =
        (static_cast<std::uint64_t>(mask) << 8) | static_cast<unsigned>(room);
    if (const auto it = seen.find(state); it != seen.end()) {
      // An endless cycle from step i: prefix + γ^i · C / (1 − γ^L).
      const int i = it->second, length = static_cast<int>(rewards.size()) - i;
      double prefix = 0.0, cycle = 0.0, g = 1.0;
      for (int t = 0; t < i; ++t, g *= gamma) prefix += g * rewards[t];
      const double gi = g;
      g = 1.0;
      for (int t = i; t < i + length; ++t, g *= gamma) cycle += g * rewards[t];
      out.discounted_return = prefix + gi * cycle / (1.0 - g);
      out.undiscounted_return = -INFINITY;
      out.terminated = false;
      return out;
    }
    seen[state] = static_cast<int>(rewards.size());
    const int k = choose(room, mask);
    const int to = mdp.neighbour(room, k);
    rewards.push_back(mdp.reward(room, k, mask));
    if (!((mask >> to) & 1u)) out.order.push_back(mdp.label(to));
    out.moves.push_back(mdp.label(to));
    mask |= 1u << to;
    room = to;
  }
  double g = 1.0;
  for (double r : rewards) {
    out.discounted_return += g * r;
    out.undiscounted_return += r;
    g *= gamma;
  }
  out.terminated = true;
  return out;
}

}  // namespace marblebot::learning
