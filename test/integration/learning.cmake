# The learner in the whole stack, over UDP multicast in a private namespace: ROOM_PLAN
# followed from tick 0, the store holding each run's finds, a corrupt store refused.
if(TARGET marblebot-learner AND TARGET marblebot-planner AND TARGET marblebot-sim
   AND TARGET marblebot-perception AND TARGET marblebot-control)
  marblebot_integration_test(integration.learning_mission TIMEOUT 600 COMMAND
    ${CMAKE_CURRENT_SOURCE_DIR}/learning_mission.sh ${CMAKE_SOURCE_DIR}
    ${CMAKE_BINARY_DIR}/test-output/learning/mission ${CMAKE_SOURCE_DIR}/worlds/fiveroom.yaml)
  set_tests_properties(integration.learning_mission PROPERTIES ENVIRONMENT BUILD_DIR=${CMAKE_BINARY_DIR})
endif()
