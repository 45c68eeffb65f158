# learning: the seed's room-order MDP, exact DP, Q-learning, the heuristic for big buildings,
# the store of finds -> marblebot_learning (pure, no LCM) and marblebot-learner.
marblebot_library(marblebot_learning
  SOURCES mdp.cc rollout.cc dp.cc q_learning.cc heuristic.cc plan.cc graph_file.cc
          solve_command.cc
  DEPS marblebot_core nlohmann_json::nlohmann_json)

marblebot_executable(marblebot-learner
  SOURCES learner_main.cc
  DEPS marblebot_learning CLI11::CLI11)
