#include "learning/solve_command.h"

#include <iostream>

#include "learning/dp.h"
#include "learning/graph_file.h"

namespace marblebot::learning {

nlohmann::json solveJson(const RoomMdp& mdp, const Plan& plan) {
  nlohmann::json out = {{"method", methodName(plan.method)},
                        {"policy", plan.policy},
                        {"rooms", mdp.rooms()},
                        {"start", mdp.label(mdp.start())},
                        {"return", plan.rollout.discounted_return},
                        {"order", plan.rollout.order},
                        {"moves", plan.rollout.moves},
                        {"terminated", plan.rollout.terminated},
                        {"order_completed", plan.completed}};
  if (plan.optimum) {
    out["optimum"] = *plan.optimum;
    out["gap"] = plan.gap();
  }
  if (plan.method == Method::kQ) {
    out["episodes"] = plan.episodes;
    out["updates"] = plan.updates;
    out["fell_back_to_dp"] = plan.fell_back;
  }
  if (mdp.rooms() <= kMaxDenseRooms) {
    const DpSolution dp(mdp);
    const int s = mdp.start();
    nlohmann::json q = nlohmann::json::object();
    for (int k = 0; k < mdp.degree(s); ++k) {
      nlohmann::json entry = {{"reward", mdp.reward(s, k, 1u << s)}, {"dp", dp.q(s, 1u << s, k)}};
      if (k < static_cast<int>(plan.start_q.size())) entry["q_learning"] = plan.start_q[k];
      q[std::to_string(mdp.label(mdp.neighbour(s, k)))] = entry;
    }
    out["start_q"] = q;
  }
  out["seconds"] = plan.seconds;
  return out;
}

int runSolve(const SolveOptions& options) {
  const RoomMdp mdp(readRoomGraph(options.graph));
  PlanOptions plan_options;
  plan_options.method = parseMethod(options.method);
  plan_options.episodes = options.episodes;
  plan_options.q.seed = options.seed;
  plan_options.q.epsilon = options.epsilon;
  plan_options.q.alpha = options.alpha;
  const Plan plan = makePlan(mdp, plan_options);
  const nlohmann::json out = solveJson(mdp, plan);
  if (options.json) {
    std::cout << out.dump() << std::endl;
    return 0;
  }
  auto list = [](const std::vector<int>& v) {
    std::string s;
    for (int x : v) s += (s.empty() ? "" : " ") + std::to_string(x);
    return s;
  };
  std::cout << options.graph << ": " << mdp.rooms() << " rooms, start " << mdp.label(mdp.start())
            << ", method " << methodName(plan.method) << " (" << plan.policy << ")\n"
            << "return " << plan.rollout.discounted_return
            << (plan.rollout.terminated ? ""
                                        : " (the greedy policy loops: never visits every room)")
            << "\norder  " << list(plan.rollout.order) << "\nmoves  " << list(plan.rollout.moves)
            << "\n";
  if (plan.optimum)
    std::cout << "optimum " << *plan.optimum << ", gap " << 100.0 * plan.gap() << " %\n";
  if (plan.method == Method::kQ)
    std::cout << "episodes " << plan.episodes << ", updates " << plan.updates << "\n";
  return 0;
}

}  // namespace marblebot::learning
