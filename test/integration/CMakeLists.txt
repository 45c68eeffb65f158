# Multi-process tests: each scenario runs under test/netns-run (a private network
# namespace with multicast on loopback when root, else a unique udpm port with ttl=0),
# with a time bound, leaving no process behind. Each part keeps its scenarios in
# <part>.cmake beside this file.
set(NETNS_RUN ${CMAKE_SOURCE_DIR}/test/netns-run)

# marblebot_integration_test(name TIMEOUT seconds COMMAND cmd args...)
# A multi-step scenario goes in a script beside this file: an argument with a ';' (such as
# bash -c "a; b") would be split into several by the list re-expansion below, so that only
# its first clause ran. Such an argument is refused at configure time.
function(marblebot_integration_test name)
  math(EXPR last "${ARGC} - 1")
  foreach(i RANGE 1 ${last})
    if("${ARGV${i}}" MATCHES ";")
      message(FATAL_ERROR "marblebot_integration_test(${name}): argument ${i} contains ';' "
                          "and would be split; put the scenario in a script")
    endif()
  endforeach()
  cmake_parse_arguments(ARG "" "TIMEOUT" "COMMAND" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 60)
  endif()
  math(EXPR ARG_TIMEOUT "${ARG_TIMEOUT} * ${MARBLEBOT_TIMEOUT_SCALE}")  # sanitizer trees
  add_test(NAME ${name}
           COMMAND ${NETNS_RUN} --timeout ${ARG_TIMEOUT} -- ${ARG_COMMAND}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  math(EXPR ctest_timeout "${ARG_TIMEOUT} + 15")
  set_tests_properties(${name} PROPERTIES TIMEOUT ${ctest_timeout} LABELS integration)
endfunction()

foreach(part common sim perception control planning learning tools stack)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
  endif()
endforeach()

# Label `long`: the whole fiveroom missions, 35-76 s each in the sanitizer tree. They run in
# build/ (tools/test) every time; CI's sanitizer phase leaves them out (SANITIZE_EXCLUDE in
# .ci/run) to stay inside its 30-minute budget, the smallworld missions and the bus fuzz
# test covering the same code there. `tools/sanitize asan` alone runs them too
# (docs/testing.md, "CI").
foreach(t mission_fiveroom mission_chain_determinism mission_realtime_fiveroom
        fault_planner_resume stack_nothing_lost learning_mission)
  if(TEST integration.${t})
    set_property(TEST integration.${t} APPEND PROPERTY LABELS long)
  endif()
endforeach()
