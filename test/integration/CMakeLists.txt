# Multi-process tests: each scenario runs under test/netns-run (a private network
# namespace with multicast on loopback when root, else a unique udpm port with ttl=0),
# with a time bound, leaving no process behind. Each part keeps its scenarios in
# <part>.cmake beside this file.
set(NETNS_RUN ${CMAKE_SOURCE_DIR}/test/netns-run)

# marblebot_integration_test(name TIMEOUT seconds COMMAND cmd args...)
function(marblebot_integration_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "COMMAND" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 60)
  endif()
  add_test(NAME ${name}
           COMMAND ${NETNS_RUN} --timeout ${ARG_TIMEOUT} -- ${ARG_COMMAND}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  math(EXPR ctest_timeout "${ARG_TIMEOUT} + 15")
  set_tests_properties(${name} PROPERTIES TIMEOUT ${ctest_timeout} LABELS integration)
endfunction()

foreach(part common sim perception control planning learning tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
  endif()
endforeach()
