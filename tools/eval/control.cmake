# control evaluation: the scenario generator (a library the integration tests' judge and
# its unit test share) and marblebot-control-eval (simulator + controller in one process).
marblebot_library(marblebot_control_eval
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/control_eval_scenarios.cc
  DEPS marblebot_common)

if(TARGET marblebot_sim AND TARGET marblebot_sim_sensors)
  marblebot_executable(marblebot-control-eval
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/control_eval.cc
    DEPS marblebot_control_eval marblebot_control marblebot_sim marblebot_planning PkgConfig::OPENCV
         nlohmann_json::nlohmann_json CLI11::CLI11)
endif()
