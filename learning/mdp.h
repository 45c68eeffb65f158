// The seed's room-order MDP (its section 3.5 and appendix A.3), exactly:
//   state    (current room, set of visited rooms); terminal once every room is visited.
//   actions  move to an adjacent room.
//   reward   reward_scale × p(next) / max p on the first entry to `next` (0 on later
//            entries), minus dist_factor × distance / dist_unit on every move.
//   discount gamma.
// The start room counts as visited from the start (its reward is a constant the policy
// cannot change, so it is not part of the return; see docs/learning.md).
//
// Rooms are indexed 0..n-1 in ascending label order; a visited set is a bit mask, so the
// dense solvers (DP, Q-learning) take at most kMaxDenseRooms rooms.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace marblebot::learning {

inline constexpr int kMaxDenseRooms = 16;

struct MdpParams {
  double reward_scale = 20.0;
  double dist_factor = 1.2;
  double dist_unit = 1.0;  // distances are divided by this (the graph's unit)
  double gamma = 0.9;
};

struct GraphEdge {
  int a = 0;  // room labels
  int b = 0;
  double length = 0.0;  // in the graph's distance unit (m for a world's graph)
};

// A room graph as `marblebot-learner solve --graph` reads it (learning/graph_file.h).
struct RoomGraphSpec {
  int start = 0;                 // label of the start room
  std::vector<int> labels;       // ascending
  std::vector<double> p;         // per label, same order (any positive scale)
  std::vector<GraphEdge> edges;  // undirected
  MdpParams params;
};

class RoomMdp {
 public:
  // Throws std::invalid_argument when the spec breaks an invariant that graph_file.h
  // checks with a proper message (unknown room, negative length, no positive p, ...).
  explicit RoomMdp(const RoomGraphSpec& spec);

  int rooms() const { return static_cast<int>(labels_.size()); }
  int start() const { return start_; }  // index
  int label(int room) const { return labels_[room]; }
  int index(int label) const;  // -1 if unknown
  const MdpParams& params() const { return params_; }
  double gamma() const { return params_.gamma; }

  int degree(int room) const { return static_cast<int>(adj_[room].size()); }
  int maxDegree() const { return max_degree_; }
  int neighbour(int room, int k) const { return adj_[room][k].to; }
  double length(int room, int k) const { return adj_[room][k].length; }
  // dist_factor × length / dist_unit of move k from `room`.
  double moveCost(int room, int k) const { return adj_[room][k].cost; }
  // reward_scale × p / max p.
  double entryReward(int room) const { return entry_[room]; }
  double probability(int room) const { return p_[room]; }

  // The reward of move k from `room` when `visited` rooms were visited before it.
  double reward(int room, int k, const std::vector<bool>& visited) const {
    const int to = neighbour(room, k);
    return (visited[to] ? 0.0 : entry_[to]) - moveCost(room, k);
  }
  double reward(int room, int k, std::uint32_t visited) const {
    const int to = neighbour(room, k);
    return ((visited >> to) & 1u ? 0.0 : entry_[to]) - moveCost(room, k);
  }
  std::uint32_t fullMask() const { return rooms() >= 32 ? ~0u : (1u << rooms()) - 1u; }

  // Shortest path lengths (graph unit) between every pair, by Floyd–Warshall, and the
  // next hop on a shortest path (for the heuristic's tours). next[a][b] = -1 if a == b.
  const std::vector<std::vector<double>>& shortest() const { return shortest_; }
  const std::vector<std::vector<int>>& nextHop() const { return next_; }

 private:
  struct Move {
    int to;
    double length;
    double cost;
  };
  std::vector<int> labels_;
  std::vector<double> p_;
  std::vector<double> entry_;
  std::vector<std::vector<Move>> adj_;
  std::vector<std::vector<double>> shortest_;
  std::vector<std::vector<int>> next_;
  MdpParams params_;
  int start_ = 0;
  int max_degree_ = 0;
};

// A deterministic policy followed from the start: the moves, the rooms in order of first
// visit (the start first), the discounted return. A policy that loops forever without
// visiting every room has terminated = false and the return of its endless cycle.
struct Rollout {
  std::vector<int> order;  // labels, start first
  std::vector<int> moves;  // labels of the rooms moved to, in order
  double discounted_return = 0.0;
  double undiscounted_return = 0.0;
  bool terminated = false;
};

}  // namespace marblebot::learning
