# The simulator's real-time factor in one process, and the time per scan and per frame
# (Google Benchmark). Separate commands, not ctest tests.
if(TARGET marblebot_sim AND TARGET marblebot_sim_sensors)
  marblebot_executable(marblebot-bench-sim
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/sim_bench.cc
    DEPS marblebot_sim nlohmann_json::nlohmann_json CLI11::CLI11)
endif()
if(TARGET marblebot_sim_sensors)
  marblebot_executable(marblebot-bench-sim-sensors
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/sim_sensors_bench.cc
    DEPS marblebot_sim_sensors benchmark::benchmark)
endif()
