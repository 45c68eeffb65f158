// The learner's plan for buildings too big for the dense solvers (more than
// kMaxDenseRooms rooms: automatic segmentation can give 20–25). No state space: a tour.
//
// A plan is an order of target rooms; it is walked along shortest paths (rooms crossed on
// the way count as visited, and earn their reward, as in the MDP), and scored by the
// MDP's discounted return. Construction: probability-weighted nearest neighbour (from the
// current room, the unvisited room whose walk earns the most discounted reward, its own
// and the rooms crossed). Improvement: 2-opt (reverse a stretch of the order) and or-opt
// (move a stretch of one to three rooms elsewhere) while either raises the return. Its gap
// to DP is measured wherever DP is feasible (docs/learning.md).
#pragma once

#include <vector>

#include "learning/mdp.h"

namespace marblebot::learning {

inline constexpr const char* kHeuristicName = "greedy_2opt";

// Walks `targets` (room indices) in order from the start: the moves, first visits, return.
Rollout walkOrder(const RoomMdp& mdp, const std::vector<int>& targets);

struct HeuristicResult {
  Rollout rollout;             // the walk of `targets`
  std::vector<int> targets;    // the plan: room indices; no 2-opt or or-opt move raises its return
  double greedy_return = 0.0;  // before improvement
  int improvements = 0;
};

HeuristicResult solveHeuristic(const RoomMdp& mdp);

}  // namespace marblebot::learning
