// marblebot-bench-learning: the learner's speed (docs/benchmarks.md, Learning).
//   BM_QLearning/<graph>   Q-learning episodes with the seed's α 0.1, ε 0.05; items = updates
//   BM_Dp/<graph>          the exact DP solve (every reachable visited set)
//   BM_Heuristic/<graph>   the greedy 2-opt tour
// Graphs: the seed's five and fourteen rooms (learning/examples/) and a 16-room grid, the
// dense solvers' limit.
#include <benchmark/benchmark.h>

#include <string>

#include "learning/dp.h"
#include "learning/graph_file.h"
#include "learning/heuristic.h"
#include "learning/q_learning.h"

namespace ml = marblebot::learning;

namespace {

ml::RoomGraphSpec graph(int which) {
  if (which == 5) return ml::readRoomGraph(MARBLEBOT_LEARNING_EXAMPLES "/fiveroom_seed.json");
  if (which == 14) return ml::readRoomGraph(MARBLEBOT_LEARNING_EXAMPLES "/fourteen_seed.json");
  ml::RoomGraphSpec spec;  // a 4 × 4 grid of rooms
  spec.start = 1;
  spec.params.dist_factor = 0.6;
  for (int i = 0; i < 16; ++i) {
    spec.labels.push_back(i + 1);
    spec.p.push_back(0.02 + 0.01 * ((i * 5) % 7));
    if (i % 4 < 3) spec.edges.push_back({i + 1, i + 2, 3.0 + (i % 3)});
    if (i < 12) spec.edges.push_back({i + 1, i + 5, 2.5 + (i % 2)});
  }
  return spec;
}

void BM_QLearning(benchmark::State& state) {
  const ml::RoomMdp mdp(graph(static_cast<int>(state.range(0))));
  ml::QLearner learner(mdp, ml::QParams{});
  learner.train(1000);  // past the first, shortest episodes
  const long before = learner.updates();
  for (auto _ : state) benchmark::DoNotOptimize(learner.episode());
  state.SetItemsProcessed(learner.updates() - before);
}
BENCHMARK(BM_QLearning)->Arg(5)->Arg(14)->Arg(16);

void BM_Dp(benchmark::State& state) {
  const ml::RoomMdp mdp(graph(static_cast<int>(state.range(0))));
  for (auto _ : state) {
    const ml::DpSolution dp(mdp);
    benchmark::DoNotOptimize(dp.startValue());
  }
  state.SetLabel(std::to_string(mdp.rooms()) + " rooms");
}
BENCHMARK(BM_Dp)->Arg(5)->Arg(14)->Arg(16)->Unit(benchmark::kMillisecond);

void BM_Heuristic(benchmark::State& state) {
  const ml::RoomMdp mdp(graph(static_cast<int>(state.range(0))));
  for (auto _ : state) benchmark::DoNotOptimize(ml::solveHeuristic(mdp).rollout.discounted_return);
}
BENCHMARK(BM_Heuristic)->Arg(14)->Arg(16)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
