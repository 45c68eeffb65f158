# learning: the seed's room-order MDP, exact DP, Q-learning, the heuristic for big buildings,
# the store of finds -> marblebot_learning (pure, no LCM) and marblebot-learner.
marblebot_library(marblebot_learning
  SOURCES mdp.cc rollout.cc dp.cc q_learning.cc heuristic.cc plan.cc graph_file.cc
          solve_command.cc find_store.cc run_tracker.cc world_graph.cc
  DEPS marblebot_planning marblebot_core nlohmann_json::nlohmann_json)

# The node and `solve`: one executable.
# The node's message conversion, shared with its fuzz target (test/fuzz).
marblebot_library(marblebot_learning_messages
  SOURCES event_message.cc
  DEPS marblebot_learning marblebot_lcm_node)

marblebot_executable(marblebot-learner
  SOURCES learner_main.cc learner_node.cc
  DEPS marblebot_learning_messages CLI11::CLI11)
