# The pictures in docs/sim-sensors.md (offline, OpenCV).
if(TARGET marblebot_sim_sensors)
  marblebot_executable(marblebot-sim-sensors-pictures
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/sim_sensors_pictures.cc
    DEPS marblebot_sim_sensors PkgConfig::OPENCV CLI11::CLI11)
endif()
