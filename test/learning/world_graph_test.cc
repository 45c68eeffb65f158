// A world's room graph as the learner's MDP: the project's bigworld and fiveroom, the
// store's probabilities fed into it.
#include "learning/world_graph.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "common/world.h"
#include "learning/dp.h"
#include "learning/find_store.h"
#include "learning/plan.h"

namespace ml = marblebot::learning;

namespace {
ml::WorldGraph load(const std::string& name) {
  const auto world = marblebot::loadWorld(std::string(MARBLEBOT_SOURCE_DIR) + "/worlds/" + name);
  return ml::worldGraph(world, marblebot::planning::buildRoomGraph(world),
                        ml::MdpParams{20.0, 1.2, 10.0, 0.9});
}
}  // namespace

TEST(WorldGraph, FiveroomIsTheSeedsTopology) {
  const ml::WorldGraph g = load("fiveroom.yaml");
  EXPECT_EQ(g.spec.start, 3);
  EXPECT_EQ(g.spec.labels, (std::vector<int>{1, 2, 3, 4, 5}));
  std::vector<std::pair<int, int>> edges;
  for (const auto& e : g.spec.edges) {
    edges.emplace_back(e.a, e.b);
    EXPECT_GT(e.length, 3.0);  // metres between interior points
  }
  EXPECT_EQ(edges, (std::vector<std::pair<int, int>>{{1, 2}, {2, 3}, {3, 4}, {3, 5}}));
  EXPECT_DOUBLE_EQ(g.spec.params.dist_unit, 10.0);
  EXPECT_TRUE(g.unreachable.empty());
}

TEST(WorldGraph, BigworldWithTheStoresProbabilities) {
  ml::WorldGraph g = load("bigworld.yaml");
  ASSERT_EQ(g.spec.labels.size(), 14u);
  EXPECT_EQ(g.spec.start, 1);
  EXPECT_EQ(g.spec.edges.size(), 15u);
  // Every find in room 4 (the closet): it becomes the likeliest room and the plan's first.
  const auto p = ml::roomProbabilities({{4, 200}}, g.areas, 20.0);
  for (std::size_t i = 0; i < g.spec.labels.size(); ++i) g.spec.p[i] = p.at(g.spec.labels[i]);
  const ml::RoomMdp mdp(g.spec);
  const ml::Rollout optimum = ml::DpSolution(mdp).policy();
  ASSERT_GE(optimum.order.size(), 2u);
  EXPECT_EQ(optimum.order[0], 1);
  EXPECT_EQ(optimum.order[1], 4);
  // Every other room is now worth less than the way there: the optimum loops for ever
  // once room 4 is searched. The plan still names every room.
  EXPECT_FALSE(optimum.terminated);
  ml::PlanOptions options;
  options.method = ml::Method::kDp;
  const ml::Plan plan = ml::makePlan(mdp, options);
  EXPECT_TRUE(plan.completed);
  std::vector<int> order = plan.rollout.order;
  EXPECT_EQ(std::vector<int>(order.begin(), order.begin() + 2), (std::vector<int>{1, 4}));
  std::sort(order.begin(), order.end());
  EXPECT_EQ(order, g.spec.labels);
}
