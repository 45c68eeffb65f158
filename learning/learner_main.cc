// marblebot-learner: the room search order, learned from the stack's own runs.
//   marblebot-learner solve --graph G.json [--method dp|q|heuristic] ...   the MDP alone
//   marblebot-learner --world W [--store F] ...                             the LCM node
// The logic is in marblebot_learning; this file parses the command line.
#include <iostream>

#include "common/cli.h"
#include "common/log.h"
#include "learning/learner_node.h"
#include "learning/solve_command.h"

namespace mb = marblebot;
namespace ml = marblebot::learning;

namespace {
constexpr const char* kName = "marblebot-learner";
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "marblebot-learner: the order in which to search the rooms, by the seed's MDP (Q-learning,\n"
      "checked against exact DP), from the marbles found per room in earlier runs.\n"
      "`solve` solves an explicit room graph file and prints the result."};
  ml::SolveOptions solve;
  CLI::App* solve_cmd = app.add_subcommand("solve", "solve the MDP of a room graph file (JSON)");
  solve_cmd->add_option("--graph", solve.graph, "room graph JSON (learning/graph_file.h)")
      ->required();
  solve_cmd->add_option("--method", solve.method, "dp, q or heuristic")
      ->check(CLI::IsMember({"dp", "q", "heuristic"}))
      ->capture_default_str();
  solve_cmd->add_option("--episodes", solve.episodes, "Q-learning episodes (0: by size)")
      ->check(CLI::NonNegativeNumber);
  solve_cmd->add_option("--seed", solve.seed, "Q-learning seed")->capture_default_str();
  solve_cmd->add_option("--epsilon", solve.epsilon, "exploration rate")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  solve_cmd->add_option("--alpha", solve.alpha, "learning rate")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  solve_cmd->add_flag("--json", solve.json, "print one JSON object");
  ml::NodeOptions node;
  std::string method = "q";
  mb::addLcmUrlOption(app, node.url);
  app.add_option("--world", node.world, "world YAML or floor-plan PNG (its map and rooms only)");
  app.add_option("--store", node.store,
                 "the store of finds (default $XDG_DATA_HOME/marblebot/finds.json)");
  app.add_option("--method", method, "q, dp or heuristic (above 16 rooms always heuristic)")
      ->check(CLI::IsMember({"dp", "q", "heuristic"}))
      ->capture_default_str();
  app.add_option("--episodes", node.plan.episodes, "Q-learning episodes (0: by size)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--seed", node.plan.q.seed, "Q-learning seed")->capture_default_str();
  app.add_option("--epsilon", node.plan.q.epsilon, "exploration rate")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--reward-scale", node.params.reward_scale,
                 "reward of entering the likeliest room")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--dist-factor", node.params.dist_factor, "cost per distance unit")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--dist-unit", node.params.dist_unit, "m per distance unit")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--gamma", node.params.gamma, "discount")
      ->check(CLI::Range(0.0, 0.999999))
      ->capture_default_str();
  app.add_option("--prior", node.prior_strength, "Dirichlet prior strength, marbles spread by area")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_flag("--observe", node.observe, "record the finds only: publish no ROOM_PLAN");
  app.add_flag("--segment", node.segment, "segment the map into rooms even when it has labels");
  app.add_option("--planner-wait", node.planner_wait,
                 "s of wall time to wait for the planner's HEARTBEAT")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  return mb::runMain(kName, app, argc, argv, [&] {
    if (*solve_cmd) return ml::runSolve(solve);
    if (node.world.empty()) throw CLI::RequiredError("--world");
    node.url = mb::resolveLcmUrl(node.url);
    node.plan.method = ml::parseMethod(method);
    return ml::runLearnerNode(node);
  });
}
