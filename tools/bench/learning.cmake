# Included from tools/CMakeLists.txt. Google Benchmark of the learner: Q-learning updates
# per second, the DP solve, the heuristic (graphs from learning/examples/).
if(TARGET marblebot_learning)
  marblebot_executable(marblebot-bench-learning
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/learning_bench.cc
    DEPS marblebot_learning benchmark::benchmark)
  target_compile_definitions(marblebot-bench-learning PRIVATE
    MARBLEBOT_LEARNING_EXAMPLES="${CMAKE_SOURCE_DIR}/learning/examples")
endif()
