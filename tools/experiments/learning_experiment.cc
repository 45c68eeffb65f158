// marblebot-learning-experiment: the seed's learning tests, reproduced, and the learner's
// convergence (docs/benchmarks.md, Learning). Each prints a table and writes CSV files
// into --out; tools/experiments/learning draws the PNG plots from them.
//   a1           the spawn distribution: 50 runs × 20 marbles of the simulator's own spawner
//                on a world (default bigworld) → marbles per room and area-normalised
//                probabilities (the seed's tables 2 and 3)
//   a3           ε ∈ {0.01 … 0.5}, 100 trials each on the seed's five rooms from room 3:
//                average reward and iterations per episode against episodes (its figure 7)
//   table1       the start state's Q-values on five rooms, Q-learning's beside DP's, and the
//                seed's table 1 beside our immediate rewards
//   convergence  the greedy policy's gap to DP against episodes, five and fourteen rooms
//   heuristic    the greedy 2-opt tour's gap to DP on --trials random buildings of 8-16 rooms
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>

#include "common/cli.h"
#include "common/data_path.h"
#include "common/progress.h"
#include "common/rng.h"
#include "common/world.h"
#include "learning/dp.h"
#include "learning/find_store.h"
#include "learning/graph_file.h"
#include "learning/heuristic.h"
#include "learning/q_learning.h"
#include "planning/room_graph.h"
#include "sim/marble_spawn.h"

namespace mb = marblebot;
namespace ml = marblebot::learning;

namespace {

constexpr const char* kName = "marblebot-learning-experiment";

// The seed's appendix A.1 (tables 2 and 3) and table 1 (rows Start, 1..5; columns the same).
const std::map<int, int> kSeedTable2 = {{1, 5},   {2, 65},   {3, 75},  {4, 52},  {5, 72},
                                        {6, 158}, {7, 17},   {8, 118}, {9, 100}, {10, 22},
                                        {11, 75}, {12, 160}, {13, 47}, {14, 34}};
const std::map<int, double> kSeedTable3 = {
    {1, 0.012232},  {2, 0.061057},  {3, 0.078610},  {4, 0.059975}, {5, 0.117993},
    {6, 0.098801},  {7, 0.019629},  {8, 0.099063},  {9, 0.114518}, {10, 0.027633},
    {11, 0.044562}, {12, 0.130379}, {13, 0.072915}, {14, 0.062541}};
constexpr double kN = -100.0;  // the seed's mark for "no such move"
const double kSeedTable1[6][6] = {
    {0, kN, kN, 13.33971, kN, kN},       {kN, 0, 8.681309, kN, kN, kN},
    {kN, 0.405394, 0, 10.74771, kN, kN}, {kN, kN, 7.757309, 0, 7.837891, 17.456},
    {kN, kN, kN, 11.01171, 0, kN},       {kN, kN, kN, 10.79571, kN, 0}};

struct Options {
  std::string command;
  std::string out = "out/experiments/learning";
  std::string world;
  std::string graph;
  int runs = 50;
  int trials = 100;
  long episodes = 0;  // 0: a3 1000, table1 10000
  std::uint64_t seed = 1;
};

std::ofstream csvFile(const Options& o, const std::string& name) {
  std::ofstream f(o.out + "/" + name);
  if (!f) throw std::runtime_error(o.out + "/" + name + ": cannot write");
  return f;
}

std::string example(const std::string& name) { return mb::dataFile("learning/examples/" + name); }

int a1(const Options& o) {
  const std::string path = o.world.empty() ? mb::dataFile("worlds/bigworld.yaml") : o.world;
  const mb::World world = mb::loadWorld(path);
  const auto rooms = marblebot::planning::buildRoomGraph(world);
  mb::sim::SpawnRules rules;
  rules.count = world.marbles.count;
  rules.radius = world.marbles.radius;
  std::map<int, int> counts;
  std::map<int, double> areas;
  for (const auto& r : rooms.rooms()) counts[r.label] = 0, areas[r.label] = r.area;
  int total = 0, outside = 0;
  mb::Progress progress = mb::Progress::onStderr("learning a1", o.runs, "runs");
  for (int run = 1; run <= o.runs; ++run, progress.step()) {
    // The simulator's own draw for seed `run` (its marble stream is stream 0).
    for (const auto& m : mb::sim::spawnMarbles(world, rules, mb::streamSeed(run, 0))) {
      const int room = world.roomAt(m.position);
      ++total;
      if (room > 0)
        ++counts[room];
      else
        ++outside;
    }
  }
  progress.finish();
  const auto p = ml::roomProbabilities(counts, areas, 0.0);  // the seed's rule: no prior
  double weight_sum = 0.0;
  for (const auto& [room, w] : world.marbles.spawn_weights) weight_sum += w;
  auto csv = csvFile(o, "a1.csv");
  csv << "room,area_m2,marbles,share,expected_share,p_area_normalised,seed_marbles,seed_p\n";
  std::cout << world.name << ": " << o.runs << " runs x " << rules.count << " marbles = " << total
            << " (" << outside << " in no room)\n"
            << "room  area m²  marbles  share   expected  p (÷ area)  seed marbles  seed p\n";
  for (const auto& [room, n] : counts) {
    const auto w = world.marbles.spawn_weights.find(room);
    const double expected =
        w == world.marbles.spawn_weights.end() || weight_sum == 0.0 ? NAN : w->second / weight_sum;
    const auto seed_n = kSeedTable2.find(room);
    const auto seed_p = kSeedTable3.find(room);
    csv << room << ',' << areas[room] << ',' << n << ',' << double(n) / total << ',' << expected
        << ',' << p.at(room) << ',' << (seed_n == kSeedTable2.end() ? 0 : seed_n->second) << ','
        << (seed_p == kSeedTable3.end() ? NAN : seed_p->second) << '\n';
    std::cout << std::setw(4) << room << std::setw(9) << std::fixed << std::setprecision(1)
              << areas[room] << std::setw(9) << n << std::setprecision(4) << std::setw(8)
              << double(n) / total << std::setw(10) << expected << std::setw(12)
              << std::setprecision(6) << p.at(room) << std::setw(14)
              << (seed_n == kSeedTable2.end() ? 0 : seed_n->second) << std::setw(10)
              << (seed_p == kSeedTable3.end() ? NAN : seed_p->second) << '\n';
  }
  return 0;
}

int a3(const Options& o) {
  const ml::RoomMdp mdp(
      ml::readRoomGraph(o.graph.empty() ? example("fiveroom_seed.json") : o.graph));
  const ml::DpSolution dp(mdp);
  const std::vector<double> epsilons = {0.01, 0.025, 0.05, 0.075, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5};
  auto csv = csvFile(o, "a3.csv");
  csv << "epsilon,episode,avg_reward,avg_iterations\n";
  std::cout << "A.3 on " << mdp.rooms() << " rooms from room " << mdp.label(mdp.start()) << ": "
            << o.trials << " trials x " << o.episodes << " episodes per epsilon (alpha 0.1, gamma "
            << mdp.gamma() << ")\n"
            << "epsilon  reward (last 10 %)  iterations (last 10 %)  greedy optimal at the end\n";
  mb::Progress progress =
      mb::Progress::onStderr("learning a3", long(epsilons.size()) * o.trials, "trials");
  for (double eps : epsilons) {
    std::vector<double> reward(o.episodes, 0.0), steps(o.episodes, 0.0);
    int optimal = 0;
    for (int t = 0; t < o.trials; ++t, progress.step()) {
      ml::QParams params;
      params.epsilon = eps;
      params.seed = mb::streamSeed(o.seed, static_cast<std::uint64_t>(t));
      ml::QLearner q(mdp, params);
      for (long e = 0; e < o.episodes; ++e) {
        const ml::EpisodeStats s = q.episode();
        reward[e] += s.reward / o.trials;
        steps[e] += static_cast<double>(s.steps) / o.trials;
      }
      const ml::Rollout r = q.policy();
      optimal += r.terminated && std::abs(r.discounted_return - dp.startValue()) < 1e-9;
    }
    progress.interrupt();  // the table's row below, not in the middle of the bar
    double tail_r = 0.0, tail_s = 0.0;
    const long tail = std::max<long>(1, o.episodes / 10);
    for (long e = 0; e < o.episodes; ++e) {
      csv << eps << ',' << e + 1 << ',' << reward[e] << ',' << steps[e] << '\n';
      if (e >= o.episodes - tail) tail_r += reward[e] / tail, tail_s += steps[e] / tail;
    }
    std::cout << std::setw(7) << eps << std::setw(20) << std::fixed << std::setprecision(3)
              << tail_r << std::setw(24) << tail_s << std::setw(18) << optimal << "/" << o.trials
              << '\n';
  }
  return 0;
}

int table1(const Options& o) {
  const ml::RoomMdp mdp(
      ml::readRoomGraph(o.graph.empty() ? example("fiveroom_seed.json") : o.graph));
  const ml::DpSolution dp(mdp);
  ml::QParams params;
  params.seed = o.seed;
  ml::QLearner q(mdp, params);
  q.train(o.episodes);
  auto csv = csvFile(o, "table1.csv");
  // Part 1: the seed's table 1 against the immediate rewards with nothing visited ("Start"
  // is its virtual state before the start room, moving to it at no cost).
  csv << "from,to,seed_table1,immediate_reward\n";
  std::cout << "The seed's table 1 (rewards with no room visited) against ours (dist_factor "
            << mdp.params().dist_factor << "):\nfrom  to  seed        ours       difference\n";
  double worst = 0.0;
  for (int from = 0; from <= 5; ++from) {
    for (int to = 1; to <= 5; ++to) {
      const double seed = kSeedTable1[from][to];
      if (seed == kN || from == to) continue;
      double ours = NAN;
      if (from == 0) {
        if (to == mdp.label(mdp.start())) ours = mdp.entryReward(mdp.start());
      } else {
        const int r = mdp.index(from);
        for (int k = 0; k < mdp.degree(r); ++k) {
          if (mdp.label(mdp.neighbour(r, k)) == to) ours = mdp.reward(r, k, 0u);
        }
      }
      worst = std::max(worst, std::abs(ours - seed));
      csv << (from == 0 ? "start" : std::to_string(from)) << ',' << to << ',' << seed << ',' << ours
          << '\n';
      std::cout << std::setw(5) << (from == 0 ? "start" : std::to_string(from)) << std::setw(4)
                << to << std::fixed << std::setprecision(5) << std::setw(11) << seed
                << std::setw(11) << ours << std::setw(12) << ours - seed << '\n';
    }
  }
  std::cout << "largest difference " << worst << "\n\n";
  // Part 2: the start state's Q-values.
  auto csv2 = csvFile(o, "table1_start_q.csv");
  csv2 << "move_to,immediate_reward,q_learning,dp\n";
  const int s = mdp.start();
  std::cout << "Start state (room " << mdp.label(s) << ", only it visited), Q-learning after "
            << o.episodes << " episodes (seed " << o.seed
            << ") beside DP:\nmove to  reward     Q-learning  DP (Q*)    difference\n";
  for (int k = 0; k < mdp.degree(s); ++k) {
    const double r = mdp.reward(s, k, 1u << s), ql = q.q(s, 1u << s, k), qs = dp.q(s, 1u << s, k);
    csv2 << mdp.label(mdp.neighbour(s, k)) << ',' << r << ',' << ql << ',' << qs << '\n';
    std::cout << std::setw(7) << mdp.label(mdp.neighbour(s, k)) << std::fixed
              << std::setprecision(4) << std::setw(10) << r << std::setw(12) << ql << std::setw(11)
              << qs << std::setw(12) << ql - qs << '\n';
  }
  const ml::Rollout learned = q.policy();
  std::cout << "greedy return " << learned.discounted_return << ", DP " << dp.startValue() << '\n';
  return 0;
}

int convergence(const Options& o) {
  auto csv = csvFile(o, "convergence.csv");
  csv << "graph,episodes,seed,gap,terminated\n";
  struct Case {
    const char* file;
    std::vector<long> checkpoints;
    int seeds;
  };
  const std::vector<Case> cases = {
      {"fiveroom_seed.json", {10, 30, 100, 300, 1000, 3000, 10000}, 20},
      {"fourteen_seed.json", {1000, 3000, 10000, 30000, 100000, 300000, 1000000}, 5}};
  std::cout << "graph               episodes  median gap  worst gap  (greedy policy vs DP, % of "
               "the optimum)\n";
  long runs = 0;
  for (const auto& c : cases) runs += c.seeds;
  mb::Progress progress = mb::Progress::onStderr("learning convergence", runs, "seeds");
  for (const auto& c : cases) {
    const ml::RoomMdp mdp(ml::readRoomGraph(example(c.file)));
    const ml::DpSolution dp(mdp);
    std::map<long, std::vector<double>> gaps;
    for (int seed = 1; seed <= c.seeds; ++seed) {
      ml::QParams params;
      params.seed = static_cast<std::uint64_t>(seed);
      ml::QLearner q(mdp, params);
      for (long done = 0; long checkpoint : c.checkpoints) {
        q.train(checkpoint - done);
        done = checkpoint;
        const ml::Rollout r = q.policy();
        const double gap = (dp.startValue() - r.discounted_return) / std::abs(dp.startValue());
        gaps[checkpoint].push_back(std::max(0.0, gap));
        csv << c.file << ',' << checkpoint << ',' << seed << ',' << std::max(0.0, gap) << ','
            << r.terminated << '\n';
      }
      progress.step();
    }
    progress.interrupt();
    for (auto& [episodes, g] : gaps) {
      std::sort(g.begin(), g.end());
      const double median =
          g.size() % 2 ? g[g.size() / 2] : 0.5 * (g[g.size() / 2 - 1] + g[g.size() / 2]);
      std::cout << std::setw(18) << c.file << std::setw(11) << episodes << std::fixed
                << std::setprecision(3) << std::setw(12) << 100.0 * median << std::setw(11)
                << 100.0 * g.back() << '\n';
    }
  }
  return 0;
}

// The heuristic's gap to DP on random buildings DP can still solve: n rooms (8..16), a
// random spanning tree plus a few extra doorways, lengths 1-6 units, p uniform in
// (0.01, 0.15), the seed's constants with dist_factor 0.6.
int heuristic(const Options& o) {
  auto csv = csvFile(o, "heuristic.csv");
  csv << "case,rooms,optimum,heuristic,gap,optimum_finishes\n";
  std::mt19937_64 rng(o.seed);
  std::vector<double> gaps, looping_gaps;
  const int cases = o.trials;
  mb::Progress progress = mb::Progress::onStderr("learning heuristic", cases, "buildings");
  for (int c = 0; c < cases; ++c, progress.step()) {
    ml::RoomGraphSpec spec;
    const int n = 8 + static_cast<int>(mb::uniformIndex(rng, 9));
    spec.start = 1;
    spec.params.dist_factor = 0.6;
    for (int i = 1; i <= n; ++i) {
      spec.labels.push_back(i);
      spec.p.push_back(mb::uniform(rng, 0.01, 0.15));
      if (i > 1)
        spec.edges.push_back(
            {1 + static_cast<int>(mb::uniformIndex(rng, i - 1)), i, mb::uniform(rng, 1.0, 6.0)});
    }
    for (int extra = 0; extra < n / 4; ++extra) {
      const int a = 1 + static_cast<int>(mb::uniformIndex(rng, n)),
                b = 1 + static_cast<int>(mb::uniformIndex(rng, n));
      bool dup = a == b;
      for (const auto& e : spec.edges)
        dup = dup || (e.a == a && e.b == b) || (e.a == b && e.b == a);
      if (!dup) spec.edges.push_back({a, b, mb::uniform(rng, 1.0, 6.0)});
    }
    const ml::RoomMdp mdp(spec);
    const ml::DpSolution dp(mdp);
    const double best = dp.startValue();
    const bool finishes = dp.policy().terminated;  // else the optimum loops: no tour reaches it
    const double h = ml::solveHeuristic(mdp).rollout.discounted_return;
    const double gap = std::max(0.0, (best - h) / std::abs(best));
    (finishes ? gaps : looping_gaps).push_back(gap);
    csv << c << ',' << n << ',' << best << ',' << h << ',' << gap << ',' << finishes << '\n';
  }
  progress.finish();
  std::sort(gaps.begin(), gaps.end());
  double mean = 0.0;
  int optimal = 0;
  for (double g : gaps) mean += g / gaps.size(), optimal += g < 1e-9;
  double looping_mean = 0.0;
  for (double g : looping_gaps) looping_mean += g / looping_gaps.size();
  std::cout << looping_gaps.size() << " of " << cases
            << " random buildings have an optimum that never visits every room (a tour cannot "
               "reach it; mean gap "
            << std::setprecision(3) << 100.0 * looping_mean << " %)\n";
  std::cout << "greedy 2-opt against DP on the " << gaps.size()
            << " others (8-16 rooms): optimal in " << optimal << ", mean gap "
            << std::setprecision(3) << 100.0 * mean << " %, 95th percentile "
            << 100.0 * gaps[static_cast<std::size_t>(0.95 * (gaps.size() - 1))] << " %, worst "
            << 100.0 * gaps.back() << " %\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "marblebot-learning-experiment: the seed's learning tests (A.1, A.3, table 1) and "
      "convergence"};
  Options o;
  app.add_option("command", o.command, "a1, a3, table1, convergence or heuristic")
      ->required()
      ->check(CLI::IsMember({"a1", "a3", "table1", "convergence", "heuristic"}));
  app.add_option("--out", o.out, "folder for the CSV files")->capture_default_str();
  app.add_option("--world", o.world, "a1: the world (default bigworld)");
  app.add_option("--graph", o.graph,
                 "a3, table1: the room graph (default learning/examples/fiveroom_seed.json)");
  app.add_option("--runs", o.runs, "a1: runs")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--trials", o.trials, "a3: trials per epsilon")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--episodes", o.episodes,
                 "a3: episodes per trial (1000); table1: training episodes (10000)")
      ->check(CLI::PositiveNumber);
  app.add_option("--seed", o.seed, "first seed")->capture_default_str();
  return mb::runMain(kName, app, argc, argv, [&] {
    std::filesystem::create_directories(o.out);
    if (o.episodes == 0) o.episodes = o.command == "a3" ? 1000 : 10000;
    if (o.command == "a1") return a1(o);
    if (o.command == "a3") return a3(o);
    if (o.command == "table1") return table1(o);
    if (o.command == "heuristic") return heuristic(o);
    return convergence(o);
  });
}
