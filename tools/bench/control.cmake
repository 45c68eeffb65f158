# One controller step (Google Benchmark).
marblebot_executable(marblebot-bench-control
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/control_bench.cc
  DEPS marblebot_control benchmark::benchmark)
