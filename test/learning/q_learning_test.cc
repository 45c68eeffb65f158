// Q-learning converges to the DP policy on the seed's five rooms with a fixed seed, and
// is reproducible.
#include "learning/q_learning.h"

#include <gtest/gtest.h>

#include "graphs.h"
#include "learning/dp.h"
#include "learning/heuristic.h"
#include "learning/plan.h"

namespace ml = marblebot::learning;

TEST(QLearning, ConvergesToTheDpPolicyOnFiveRooms) {
  for (const char* name : {"fiveroom_seed.json", "fiveroom_text.json"}) {
    const ml::RoomMdp mdp(ml::readRoomGraph(ml::testing::example(name)));
    const ml::DpSolution dp(mdp);
    ml::QParams params;  // the seed's: α 0.1, ε 0.05
    params.seed = 42;
    ml::QLearner q(mdp, params);
    q.train(10000);
    const ml::Rollout learned = q.policy(), optimal = dp.policy();
    EXPECT_TRUE(learned.terminated) << name;
    EXPECT_EQ(learned.moves, optimal.moves) << name;
    EXPECT_NEAR(learned.discounted_return, dp.startValue(), 1e-9) << name;
    // Along the greedy path Q has converged to Q*.
    const int s = mdp.start();
    const int k = q.greedy(s, 1u << s);
    EXPECT_NEAR(q.q(s, 1u << s, k), dp.q(s, 1u << s, k), 1e-3) << name;
  }
}

TEST(QLearning, SameSeedSameTable) {
  const ml::RoomMdp mdp(ml::readRoomGraph(ml::testing::example("fiveroom_seed.json")));
  ml::QParams params;
  params.seed = 7;
  ml::QLearner a(mdp, params), b(mdp, params);
  a.train(500);
  b.train(500);
  EXPECT_EQ(a.updates(), b.updates());
  const int s = mdp.start();
  for (int k = 0; k < mdp.degree(s); ++k) EXPECT_EQ(a.q(s, 1u << s, k), b.q(s, 1u << s, k));
}

TEST(QLearning, TriangleOptimum) {
  const ml::RoomMdp mdp(ml::testing::triangle());
  ml::QParams params;
  params.seed = 3;
  ml::QLearner q(mdp, params);
  q.train(5000);
  EXPECT_NEAR(q.q(0, 0b001, 0), 25.2, 1e-3);
  EXPECT_EQ(q.policy().order, (std::vector<int>{1, 2, 3}));
}

// An episode's statistics: on the triangle every two-move episode is one of the two orders
// worked out by hand (graphs.h), its reward their sum and its discounted reward r0 + γ r1.
TEST(QLearning, EpisodeStatsOfATwoMoveEpisodeAreTheHandWorkedSums) {
  const ml::RoomMdp mdp(ml::testing::triangle());
  ml::QParams params;
  params.seed = 3;
  ml::QLearner q(mdp, params);
  q.train(5000);
  int two_move = 0;
  for (int i = 0; i < 50; ++i) {
    const ml::EpisodeStats e = q.episode();
    if (e.steps != 2) continue;
    ++two_move;
    if (e.reward == 27.0) {
      EXPECT_NEAR(e.discounted_reward, 9.0 + 0.9 * 18.0, 1e-9);  // 1 → 2 → 3
    } else {
      EXPECT_NEAR(e.reward, 24.0, 1e-9);
      EXPECT_NEAR(e.discounted_reward, 16.0 + 0.9 * 8.0, 1e-9);  // 1 → 3 → 2
    }
  }
  EXPECT_GE(two_move, 40);  // ε = 0.05 strays now and then; the greedy path has two moves
}

// The heuristic on the triangle, by hand (graphs.h): the shortest way from room 1 to
// room 3 crosses room 2 (1 + 2 < 4), so the greedy walk to the rich room 3 earns
// 9 + 0.9 · 18 = 25.2 (rate 25.2 / (1 − 0.81), against 9 / (1 − 0.9) for room 2 alone):
// the optimum at once, scored as the MDP's return, with nothing left to improve.
TEST(Heuristic, OnTheTriangleTheGreedyWalkIsScoredByItsReturn) {
  const ml::RoomMdp mdp(ml::testing::triangle());
  const ml::HeuristicResult h = ml::solveHeuristic(mdp);
  EXPECT_NEAR(h.greedy_return, 25.2, 1e-9);
  EXPECT_EQ(h.improvements, 0);
  EXPECT_NEAR(h.rollout.discounted_return, 25.2, 1e-9);
  EXPECT_EQ(h.rollout.order, (std::vector<int>{1, 2, 3}));
}

// The default episode counts by size (plan.h; measured in docs/benchmarks.md, Learning):
// 10^4 up to six rooms, 10^5 up to ten, 10^6 beyond.
TEST(Plan, DefaultEpisodesStepUpAfterSixAndTenRooms) {
  EXPECT_EQ(ml::defaultEpisodes(5), 10000);
  EXPECT_EQ(ml::defaultEpisodes(6), 10000);
  EXPECT_EQ(ml::defaultEpisodes(7), 100000);
  EXPECT_EQ(ml::defaultEpisodes(10), 100000);
  EXPECT_EQ(ml::defaultEpisodes(11), 1000000);
  EXPECT_EQ(ml::defaultEpisodes(14), 1000000);
}

TEST(Plan, BeyondSixteenRoomsTheHeuristicPlans) {
  ml::RoomGraphSpec spec;
  spec.start = 1;
  for (int i = 1; i <= 18; ++i) {
    spec.labels.push_back(i);
    spec.p.push_back(1.0 + i % 4);
    if (i > 1) spec.edges.push_back({i - 1, i, 1.0 + i % 3});
  }
  ml::PlanOptions options;  // asks for Q-learning
  const ml::Plan plan = ml::makePlan(ml::RoomMdp(spec), options);
  EXPECT_EQ(plan.policy, "greedy_2opt");
  EXPECT_FALSE(plan.optimum.has_value());
  EXPECT_EQ(plan.rollout.order.size(), 18u);
}

// Too few episodes to leave the first room's loop: the plan is DP's, never an incomplete order.
TEST(Plan, ALoopingQPolicyFallsBackToDp) {
  const ml::RoomMdp mdp(ml::readRoomGraph(ml::testing::example("fourteen_seed.json")));
  ml::PlanOptions options;
  options.episodes = 1;
  options.q.epsilon = 0.0;
  options.q.initial_q = 1000.0;  // optimistic: every unexplored move looks best, so it loops
  const ml::Plan plan = ml::makePlan(mdp, options);
  ASSERT_TRUE(plan.fell_back);  // deterministic: seed 1
  EXPECT_EQ(plan.policy, "dp_optimal");
  EXPECT_TRUE(plan.rollout.terminated);
  EXPECT_EQ(plan.rollout.order.size(), 14u);
}
