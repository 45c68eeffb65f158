# sim: the ODE world (physics, robot, marbles) and its sensors -> marblebot-sim.
# sensors.cmake: lidar and camera (pure, no ODE) as marblebot_sim_sensors.
# core.cmake: physics, drive, marbles, odometry, the node and tools as marblebot_sim.
foreach(piece sensors core)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${piece}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${piece}.cmake)
  endif()
endforeach()
