# Experiments: in-process evaluations (simulator + control + planning libraries together,
# lockstep by construction). Each has a wrapper script beside it (tools/experiments/NAME).
if(TARGET marblebot_sim AND TARGET marblebot_sim_sensors AND TARGET marblebot_planning)
  marblebot_executable(marblebot-planners-experiment
    SOURCES planners_experiment.cc
    DEPS marblebot_planning marblebot_control marblebot_sim PkgConfig::OPENCV CLI11::CLI11)
endif()
# The oracle tour of a recorded mission run (tools/experiments/mission).
if(TARGET marblebot_planning)
  marblebot_executable(marblebot-mission-oracle
    SOURCES mission_oracle.cc
    DEPS marblebot_planning marblebot::lcmtypes PkgConfig::LCM nlohmann_json::nlohmann_json CLI11::CLI11)
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/learning.cmake OPTIONAL)  # the learner (issue 9)
