# Included from tools/CMakeLists.txt. The perception evaluation: scoring rules and ground
# truth (pure, unit-tested in test/perception), scenes rendered by the simulator's sensors.
marblebot_library(marblebot_perception_scoring
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/perception_truth.cc ${CMAKE_CURRENT_LIST_DIR}/perception_scoring.cc
          ${CMAKE_CURRENT_LIST_DIR}/free_space.cc ${CMAKE_CURRENT_LIST_DIR}/wall_truth.cc
  DEPS marblebot_perception)
if(TARGET marblebot_sim AND TARGET marblebot_sim_sensors)
  marblebot_executable(marblebot-perception-eval
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/perception_eval.cc ${CMAKE_CURRENT_LIST_DIR}/perception_scene.cc
            ${CMAKE_CURRENT_LIST_DIR}/perception_pictures.cc
    DEPS marblebot_perception_scoring marblebot_sim_sensors marblebot_sim CLI11::CLI11
         nlohmann_json::nlohmann_json)
endif()
