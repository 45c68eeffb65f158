// marblebot-learner: the room search order, learned from the stack's own runs.
//   marblebot-learner solve --graph G.json [--method dp|q|heuristic] ...   the MDP alone
//   marblebot-learner --world W [--store F] ...                             the LCM node
// The logic is in marblebot_learning; this file parses the command line.
#include <iostream>

#include "common/cli.h"
#include "common/log.h"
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
  return mb::runMain(kName, app, argc, argv, [&] {
    if (*solve_cmd) return ml::runSolve(solve);
    std::cerr << kName << ": the node is not built yet\n";
    return mb::kExitBadInput;
  });
}
