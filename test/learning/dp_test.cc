// Exact DP on a case solved by hand, and on the seed's graphs against brute force over
// every deterministic first-visit order.
#include "learning/dp.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <random>
#include <string>
#include <vector>

#include "graphs.h"
#include "learning/heuristic.h"
#include "learning/rollout.h"

namespace ml = marblebot::learning;

TEST(Dp, TriangleSolvedByHand) {
  const ml::RoomMdp mdp(ml::testing::triangle());
  const ml::DpSolution dp(mdp);
  const std::uint32_t s0 = 0b001;  // room index 0 (label 1) visited
  EXPECT_NEAR(dp.startValue(), 25.2, 1e-9);
  EXPECT_NEAR(dp.q(0, s0, 0), 25.2, 1e-9);  // 1→2
  EXPECT_NEAR(dp.q(0, s0, 1), 23.2, 1e-9);  // 1→3
  // Inside a set: from room 3 with {1, 3} visited, 3→2 (8) beats 3→1→2 (−4 + 0.9·9).
  EXPECT_NEAR(dp.value(2, 0b101), 8.0, 1e-9);
  EXPECT_NEAR(dp.value(0, 0b101), 9.0, 1e-9);
  // From room 1 with {1, 2}: straight to 3 (16) beats through 2 (−1 + 0.9·18 = 15.2).
  EXPECT_NEAR(dp.value(0, 0b011), 16.0, 1e-9);
  EXPECT_NEAR(dp.value(1, 0b011), 18.0, 1e-9);
  const ml::Rollout policy = dp.policy();
  EXPECT_TRUE(policy.terminated);
  EXPECT_EQ(policy.order, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(policy.moves, (std::vector<int>{2, 3}));
  EXPECT_NEAR(policy.discounted_return, 25.2, 1e-9);
  EXPECT_NEAR(policy.undiscounted_return, 27.0, 1e-9);
}

// A room's moves are in the order of the rooms they lead to, and two doors to the same room
// in the order of their lengths, whatever the order of the spec's edges.
TEST(RoomMdp, MovesGoByNeighbourThenByLength) {
  ml::RoomGraphSpec spec = ml::testing::triangle();
  spec.edges = {{1, 3, 4.0}, {1, 2, 3.0}, {2, 3, 2.0}, {2, 1, 1.0}};
  const ml::RoomMdp mdp(spec);
  ASSERT_EQ(mdp.degree(0), 3);
  EXPECT_EQ(mdp.neighbour(0, 0), 1);
  EXPECT_EQ(mdp.length(0, 0), 1.0);
  EXPECT_EQ(mdp.neighbour(0, 1), 1);
  EXPECT_EQ(mdp.length(0, 1), 3.0);
  EXPECT_EQ(mdp.neighbour(0, 2), 2);
}

// Rooms are indexed by ascending label; a label the graph does not have, below, between or
// above its labels, has no index.
TEST(RoomMdp, ALabelIndexesItsRoomAndAnUnknownOneNone) {
  ml::RoomGraphSpec spec = ml::testing::triangle();
  spec.labels = {3, 5, 7};
  spec.edges = {{3, 5, 1.0}, {5, 7, 1.0}, {7, 3, 1.0}};
  spec.start = 3;
  const ml::RoomMdp mdp(spec);
  EXPECT_EQ(mdp.index(3), 0);
  EXPECT_EQ(mdp.index(5), 1);
  EXPECT_EQ(mdp.index(7), 2);
  for (int unknown : {0, 4, 6, 8}) EXPECT_EQ(mdp.index(unknown), -1) << unknown;
}

// A walk takes the shortest of parallel doors: from the triangle's start, rooms 1 and 2
// (labels 2 and 3) each have two doors to it, the shorter listed first. Walking to either
// costs the shorter door's length.
TEST(Heuristic, AWalkTakesTheShortestOfParallelDoors) {
  ml::RoomGraphSpec spec = ml::testing::triangle();
  spec.edges = {{1, 2, 1.0}, {1, 2, 3.0}, {1, 3, 2.0}, {1, 3, 6.0}, {2, 3, 2.0}};
  const ml::RoomMdp mdp(spec);
  ASSERT_EQ(mdp.degree(0), 4);
  for (const int target : {1, 2}) {
    const int shortest = target == 1 ? 0 : 2;  // the move index of the shorter door
    std::vector<bool> visited(3, false);
    visited[0] = true;
    const ml::Rollout walk = ml::walkOrder(mdp, {target});
    EXPECT_NEAR(walk.discounted_return, mdp.reward(0, shortest, visited), 1e-12) << target;
    EXPECT_EQ(walk.moves, (std::vector<int>{spec.labels[target]}));
  }
  // Two moves: the returns are the rewards' sum, and their sum discounted once per move.
  std::vector<bool> visited = {true, false, false};
  const double first = mdp.reward(0, 0, visited);
  visited[1] = true;
  int on = -1;  // the move from room 1 to room 2
  for (int k = 0; k < mdp.degree(1); ++k) on = mdp.neighbour(1, k) == 2 ? k : on;
  ASSERT_GE(on, 0);
  const double second = mdp.reward(1, on, visited);
  const ml::Rollout both = ml::walkOrder(mdp, {1, 2});
  EXPECT_NEAR(both.undiscounted_return, first + second, 1e-12);
  EXPECT_NEAR(both.discounted_return, first + mdp.gamma() * second, 1e-12);
  EXPECT_EQ(both.order, (std::vector<int>{1, 2, 3}));  // the start first
}

// On the seed's five rooms the optimum needs a move back through a visited room
// (5 → 3 → 4 → 3 → 2 → 1): the value iteration inside a set.
TEST(Dp, FiveRoomsNeedsMovesThroughVisitedRooms) {
  const ml::RoomMdp mdp(ml::readRoomGraph(ml::testing::example("fiveroom_seed.json")));
  const ml::DpSolution dp(mdp);
  const ml::Rollout policy = dp.policy();
  EXPECT_EQ(policy.moves, (std::vector<int>{5, 3, 4, 3, 2, 1}));
  EXPECT_EQ(policy.order, (std::vector<int>{3, 5, 4, 2, 1}));
  EXPECT_NEAR(policy.discounted_return, dp.startValue(), 1e-9);
  // The seed's table 1 entry 3→5 is the immediate reward 20 − 0.6·4.24 = 17.456.
  const int s = mdp.start();
  EXPECT_NEAR(mdp.reward(s, 2, 1u << s), 17.456, 1e-9);
}

// No order walked along shortest paths beats DP, and the best of them reaches it on the
// seed's graphs (its optimum is such a walk).
TEST(Dp, NoOrderBeatsTheOptimum) {
  for (const char* name : {"fiveroom_seed.json", "fiveroom_text.json"}) {
    const ml::RoomMdp mdp(ml::readRoomGraph(ml::testing::example(name)));
    const ml::DpSolution dp(mdp);
    std::vector<int> targets;
    for (int r = 0; r < mdp.rooms(); ++r) {
      if (r != mdp.start()) targets.push_back(r);
    }
    double best = -1e300;
    do {
      const double v = ml::walkOrder(mdp, targets).discounted_return;
      EXPECT_LE(v, dp.startValue() + 1e-9) << name;
      best = std::max(best, v);
    } while (std::next_permutation(targets.begin(), targets.end()));
    EXPECT_NEAR(best, dp.startValue(), 1e-9) << name;
  }
}

TEST(Rollout, ALoopingPolicyIsScoredAsItsEndlessCycle) {
  const ml::RoomMdp mdp(ml::testing::triangle());
  // 1 → 2 → 1 → 2 ...: 9, then −1 forever: 9 + 0.9·(−1)/(1 − 0.9) = 0.
  const ml::Rollout r = ml::rolloutDense(mdp, [](int, std::uint32_t) { return 0; });
  EXPECT_FALSE(r.terminated);
  EXPECT_NEAR(r.discounted_return, 9.0 - 0.9 / 0.1, 1e-9);
}

TEST(Heuristic, WithinTwoPercentOfDpOnTheSeedsFourteenRooms) {
  const ml::RoomMdp mdp(ml::readRoomGraph(ml::testing::example("fourteen_seed.json")));
  const ml::DpSolution dp(mdp);
  const ml::HeuristicResult h = ml::solveHeuristic(mdp);
  EXPECT_TRUE(h.rollout.terminated);
  EXPECT_EQ(h.rollout.order.size(), 14u);
  EXPECT_LE(h.rollout.discounted_return, dp.startValue() + 1e-9);
  EXPECT_GE(h.rollout.discounted_return, h.greedy_return);
  EXPECT_LT((dp.startValue() - h.rollout.discounted_return) / dp.startValue(), 0.02);
}

// The greedy walk picks the room of the highest reward per discount spent, gain / (1 − d).
// Start 1 between room 2 (one move, 1-2 length 1) and room 3 (two moves, 1-4-3, each
// length 1); p 2: 0.7, 3: 1.0, 4: 0.05, scale 20, dist_factor 1, unit 1, γ 0.9. By hand:
//   room 2: gain 20·0.7 − 1 = 13, d 0.9: rate 13 / 0.1 = 130;
//   room 3: gain (20·0.05 − 1) + 0.9·(20 − 1) = 17.1, d 0.81: rate 17.1 / 0.19 = 90.
// So 2 first, then 3 through 1 and 4: 13 − 0.9 + 0.81·0 + 0.729·19 = 25.951. The far
// room first (what a rate per move or per discount kept would pick) returns 23.39127.
TEST(Heuristic, TheGreedyWalkTakesTheBestRewardPerDiscountSpent) {
  ml::RoomGraphSpec spec;
  spec.start = 1;
  spec.labels = {1, 2, 3, 4};
  spec.p = {0.1, 0.7, 1.0, 0.05};
  spec.edges = {{1, 2, 1.0}, {1, 4, 1.0}, {4, 3, 1.0}};
  spec.params = {20.0, 1.0, 1.0, 0.9};
  const ml::HeuristicResult h = ml::solveHeuristic(ml::RoomMdp(spec));
  EXPECT_NEAR(h.greedy_return, 25.951, 1e-9);
  EXPECT_EQ(h.rollout.order, (std::vector<int>{1, 2, 4, 3}));
}

// A 4 × 4 grid of rooms with drawn probabilities and door-to-door lengths (the raw engine's
// integers: the same numbers on every standard library).
ml::RoomGraphSpec drawnGrid(unsigned seed) {
  std::mt19937 rng(seed);
  ml::RoomGraphSpec spec;
  spec.start = 1 + static_cast<int>(rng() % 16);
  for (int i = 1; i <= 16; ++i) {
    spec.labels.push_back(i);
    spec.p.push_back(0.01 * static_cast<double>(1 + rng() % 20));
  }
  for (int i = 0; i < 16; ++i) {
    if (i % 4 < 3) spec.edges.push_back({i + 1, i + 2, 1.0 + static_cast<double>(rng() % 8)});
    if (i < 12) spec.edges.push_back({i + 1, i + 5, 1.0 + static_cast<double>(rng() % 8)});
  }
  return spec;
}

// `improvements` counts the rounds of moves (2-opt or or-opt) that raised the return: a
// result above the greedy walk's has at least one, a result equal to it none, on 20 drawn
// grids.
TEST(Heuristic, ItsImprovementsAreTheRoundsThatRaisedTheReturn) {
  int improved = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const ml::HeuristicResult h = ml::solveHeuristic(ml::RoomMdp(drawnGrid(seed)));
    const bool better = h.rollout.discounted_return > h.greedy_return + 1e-12;
    EXPECT_EQ(h.improvements > 0, better) << "grid " << seed;
    EXPECT_GE(h.rollout.discounted_return, h.greedy_return - 1e-12) << "grid " << seed;
    improved += better;
  }
  EXPECT_GT(improved, 0) << "some drawn grid is improved";
}

// The return of `targets` after each move of the improvement: every reversal of a stretch
// (2-opt), and every move of a stretch of one to three rooms to any other place, the end of
// the order included (or-opt). The test's own enumeration, written apart from the solver's.
std::vector<double> neighbourReturns(const ml::RoomMdp& mdp, const std::vector<int>& targets) {
  std::vector<double> returns;
  const auto n = static_cast<std::ptrdiff_t>(targets.size());
  for (std::ptrdiff_t first = 0; first < n; ++first) {
    for (std::ptrdiff_t last = first + 1; last < n; ++last) {
      std::vector<int> reversed = targets;
      std::reverse(reversed.begin() + first, reversed.begin() + last + 1);
      returns.push_back(ml::walkOrder(mdp, reversed).discounted_return);
    }
  }
  for (std::ptrdiff_t len = 1; len <= 3; ++len) {
    for (std::ptrdiff_t from = 0; from + len <= n; ++from) {
      std::vector<int> rest = targets;
      rest.erase(rest.begin() + from, rest.begin() + from + len);
      for (std::ptrdiff_t to = 0; to <= static_cast<std::ptrdiff_t>(rest.size()); ++to) {
        std::vector<int> moved = rest;
        moved.insert(moved.begin() + to, targets.begin() + from, targets.begin() + from + len);
        returns.push_back(ml::walkOrder(mdp, moved).discounted_return);
      }
    }
  }
  return returns;
}

// The plan the improvement ends at is a local optimum of both moves: on 200 drawn grids, no
// reversal and no moved stretch (to any place, the end included) returns more than the plan,
// and the rollout is the plan's walk.
TEST(Heuristic, ThePlanIsALocalOptimumOfTwoOptAndOrOpt) {
  for (unsigned seed = 1; seed <= 200; ++seed) {
    const ml::RoomMdp mdp(drawnGrid(seed));
    const ml::HeuristicResult h = ml::solveHeuristic(mdp);
    EXPECT_EQ(h.targets.size(), 15u) << "grid " << seed;
    EXPECT_EQ(ml::walkOrder(mdp, h.targets).discounted_return, h.rollout.discounted_return)
        << "grid " << seed;
    for (double r : neighbourReturns(mdp, h.targets))
      ASSERT_LE(r, h.rollout.discounted_return + 1e-12) << "grid " << seed;
  }
}

// A building beyond the dense solvers: a 5 × 5 grid of rooms. Every room is planned.
TEST(Heuristic, PlansTwentyFiveRooms) {
  ml::RoomGraphSpec spec;
  spec.start = 13;
  for (int i = 1; i <= 25; ++i) {
    spec.labels.push_back(i);
    spec.p.push_back(0.01 * ((i * 7) % 11 + 1));
  }
  for (int i = 0; i < 25; ++i) {
    if (i % 5 < 4) spec.edges.push_back({i + 1, i + 2, 2.0 + (i % 3)});
    if (i < 20) spec.edges.push_back({i + 1, i + 6, 3.0 + (i % 2)});
  }
  const ml::RoomMdp mdp(spec);
  const ml::HeuristicResult h = ml::solveHeuristic(mdp);
  EXPECT_TRUE(h.rollout.terminated);
  std::vector<int> order = h.rollout.order;
  std::sort(order.begin(), order.end());
  EXPECT_EQ(order, spec.labels);
  EXPECT_EQ(h.rollout.order.front(), 13);
}
