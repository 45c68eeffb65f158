// One room order from the MDP, by the method asked for, with its gap to the optimum
// wherever DP is feasible (≤ kMaxDenseRooms rooms):
//   dp         exact dynamic programming (learning/dp.h): the optimum, policy "dp_optimal"
//   q          Q-learning (learning/q_learning.h), its greedy policy: "q_learning"; when
//              that loops without visiting every room, DP's ("dp_optimal", fell_back)
//   heuristic  the tour of learning/heuristic.h: "greedy_2opt"
// Above kMaxDenseRooms rooms dp and q are impossible and the heuristic plans instead
// (`policy` says so): a big building never blocks the mission.
#pragma once

#include <optional>
#include <string>

#include "learning/mdp.h"
#include "learning/q_learning.h"

namespace marblebot::learning {

enum class Method { kDp, kQ, kHeuristic };
Method parseMethod(const std::string& name);  // throws std::invalid_argument
const char* methodName(Method method);

struct PlanOptions {
  Method method = Method::kQ;
  long episodes = 0;  // Q-learning episodes; 0: a default by size (defaultEpisodes)
  QParams q;
};

long defaultEpisodes(int rooms);

struct Plan {
  std::string policy;  // ROOM_PLAN's policy name
  Method method = Method::kQ;
  Rollout rollout;
  std::optional<double> optimum;  // DP's start value, when DP was feasible
  double gap() const;             // (optimum − return) / |optimum|, 0 without DP
  long episodes = 0;              // Q-learning's, when it ran
  // Q-learning's greedy policy looped without visiting every room, so DP's is given.
  bool fell_back = false;
  // The policy (even DP's) never visits every room; the order was completed with the
  // heuristic's (rollout.order names every room, rollout.moves only the policy's).
  bool completed = false;
  long updates = 0;
  double seconds = 0.0;  // wall time of the solve (for logs only)
  // The Q-learning table's start-state values, [k] = Q(start, {start}, k) (method q only).
  std::vector<double> start_q;
};

Plan makePlan(const RoomMdp& mdp, const PlanOptions& options);

}  // namespace marblebot::learning
