# The learner's experiments: the seed's tests A.1, A.3, table 1 and convergence
# (tools/experiments/learning draws their plots), and the payoff (learning-payoff, a script).
if(TARGET marblebot_learning AND TARGET marblebot_sim)
  marblebot_executable(marblebot-learning-experiment
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/learning_experiment.cc
    DEPS marblebot_learning marblebot_sim CLI11::CLI11)
endif()
