// `marblebot-learner solve`: the MDP on an explicit room graph file, apart from any world.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "learning/plan.h"

namespace marblebot::learning {

struct SolveOptions {
  std::string graph;
  std::string method = "dp";
  long episodes = 0;
  std::uint64_t seed = 1;
  double epsilon = 0.05;
  double alpha = 0.1;
  bool json = false;
};

// The result as one JSON object: method, policy, rooms, start, return (discounted, from
// the start), order (first visits), moves, terminated, optimum and gap (when DP is
// feasible), episodes and updates (Q-learning), start_q (Q of the start state's moves,
// Q-learning's and DP's, by the room moved to).
nlohmann::json solveJson(const RoomMdp& mdp, const Plan& plan);

// Prints the result (one JSON object with json, else lines); returns the exit code.
int runSolve(const SolveOptions& options);

}  // namespace marblebot::learning
