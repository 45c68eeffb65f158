# Included from tools/CMakeLists.txt. Google Benchmark of each perception algorithm on
# simulator-rendered data (run from the source root).
if(TARGET marblebot_sim_sensors)
  marblebot_executable(marblebot-bench-perception
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/perception_bench.cc
    DEPS marblebot_perception marblebot_sim_sensors benchmark::benchmark)
  target_compile_definitions(marblebot-bench-perception PRIVATE
    MARBLEBOT_WORLD="${CMAKE_SOURCE_DIR}/worlds/bigworld.yaml")
endif()
