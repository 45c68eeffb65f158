#include "learning/mdp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>

namespace marblebot::learning {

RoomMdp::RoomMdp(const RoomGraphSpec& spec)
    : labels_(spec.labels), p_(spec.p), params_(spec.params) {
  const int n = rooms();
  if (n == 0) throw std::invalid_argument("no rooms");
  if (static_cast<int>(p_.size()) != n) throw std::invalid_argument("one p per room");
  if (!std::is_sorted(labels_.begin(), labels_.end()))
    throw std::invalid_argument("labels unsorted");
  start_ = index(spec.start);
  if (start_ < 0) throw std::invalid_argument("unknown start room");
  const double pmax = *std::max_element(p_.begin(), p_.end());
  if (!(pmax > 0.0)) throw std::invalid_argument("no positive p");
  if (!(params_.dist_unit > 0.0)) throw std::invalid_argument("dist_unit must be positive");
  if (!(params_.gamma >= 0.0 && params_.gamma < 1.0))
    throw std::invalid_argument("gamma in [0, 1)");
  entry_.resize(n);
  for (int i = 0; i < n; ++i) entry_[i] = params_.reward_scale * p_[i] / pmax;
  adj_.assign(n, {});
  const double inf = std::numeric_limits<double>::infinity();
  shortest_.assign(n, std::vector<double>(n, inf));
  next_.assign(n, std::vector<int>(n, -1));
  for (int i = 0; i < n; ++i) shortest_[i][i] = 0.0;
  for (const auto& e : spec.edges) {
    const int a = index(e.a), b = index(e.b);
    if (a < 0 || b < 0 || a == b || !(e.length >= 0.0)) throw std::invalid_argument("bad edge");
    const double cost = params_.dist_factor * e.length / params_.dist_unit;
    adj_[a].push_back({b, e.length, cost});
    adj_[b].push_back({a, e.length, cost});
    if (e.length < shortest_[a][b]) {
      shortest_[a][b] = shortest_[b][a] = e.length;
      next_[a][b] = b;
      next_[b][a] = a;
    }
  }
  // Neighbours in label order, parallel doors by length, so that ties break the same way
  // everywhere (std::sort keeps no order among equals: a key of its own for each move).
  for (auto& moves : adj_) {
    std::sort(moves.begin(), moves.end(), [](const Move& x, const Move& y) {
      return std::tie(x.to, x.length) < std::tie(y.to, y.length);
    });
    max_degree_ = std::max(max_degree_, static_cast<int>(moves.size()));
  }
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        if (shortest_[i][k] + shortest_[k][j] < shortest_[i][j]) {
          shortest_[i][j] = shortest_[i][k] + shortest_[k][j];
          next_[i][j] = next_[i][k];
        }
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(shortest_[start_][i])) throw std::invalid_argument("disconnected");
  }
}

int RoomMdp::index(int label) const {
  const auto it = std::lower_bound(labels_.begin(), labels_.end(), label);
  return it != labels_.end() && *it == label ? static_cast<int>(it - labels_.begin()) : -1;
}

}  // namespace marblebot::learning
