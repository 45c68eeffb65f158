#include "learning/plan.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "learning/dp.h"
#include "learning/heuristic.h"

namespace marblebot::learning {

Method parseMethod(const std::string& name) {
  if (name == "dp") return Method::kDp;
  if (name == "q") return Method::kQ;
  if (name == "heuristic") return Method::kHeuristic;
  throw std::invalid_argument("method '" + name + "' is not dp, q or heuristic");
}

const char* methodName(Method method) {
  switch (method) {
    case Method::kDp:
      return "dp";
    case Method::kQ:
      return "q";
    case Method::kHeuristic:
      return "heuristic";
  }
  return "?";
}

long defaultEpisodes(int rooms) {
  // Measured (docs/benchmarks.md, Learning): 10^4 reach the optimum on five rooms, 10^6
  // come within 2 % on fourteen.
  return rooms <= 6 ? 10000 : rooms <= 10 ? 100000 : 1000000;
}

double Plan::gap() const {
  if (!optimum || *optimum == 0.0) return 0.0;
  return (*optimum - rollout.discounted_return) / std::abs(*optimum);
}

Plan makePlan(const RoomMdp& mdp, const PlanOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  Plan plan;
  plan.method = options.method;
  std::optional<DpSolution> dp;
  if (mdp.rooms() <= kMaxDenseRooms) {
    dp.emplace(mdp);
    plan.optimum = dp->startValue();
  }
  if (!dp || options.method == Method::kHeuristic) {
    plan.method = Method::kHeuristic;
    plan.policy = kHeuristicName;
    plan.rollout = solveHeuristic(mdp).rollout;
  } else if (options.method == Method::kDp) {
    plan.policy = "dp_optimal";
    plan.rollout = dp->policy();
  } else {
    QLearner learner(mdp, options.q);
    plan.episodes = options.episodes > 0 ? options.episodes : defaultEpisodes(mdp.rooms());
    learner.train(plan.episodes);
    plan.updates = learner.updates();
    plan.policy = "q_learning";
    plan.rollout = learner.policy();
    if (!plan.rollout.terminated) {
      // Its greedy policy loops without visiting every room: the mission gets the optimum.
      plan.fell_back = true;
      plan.policy = "dp_optimal";
      plan.rollout = dp->policy();
    }
    const int s = mdp.start();
    for (int k = 0; k < mdp.degree(s); ++k) plan.start_q.push_back(learner.q(s, 1u << s, k));
  }
  if (!plan.rollout.terminated) {
    // The optimum itself can loop for ever: with discounting, bouncing between two near
    // rooms is worth more than a far room whose reward is below its distance cost. The
    // mission needs every room: the rest follow in the heuristic's order.
    plan.completed = true;
    const Rollout tour = solveHeuristic(mdp).rollout;
    for (int label : tour.order) {
      if (std::find(plan.rollout.order.begin(), plan.rollout.order.end(), label) ==
          plan.rollout.order.end()) {
        plan.rollout.order.push_back(label);
      }
    }
  }
  plan.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return plan;
}

}  // namespace marblebot::learning
