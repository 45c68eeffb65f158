# libFuzzer targets (MARBLEBOT_FUZZ, cmake/Sanitizers.cmake; built in tools/sanitize's
# build-asan tree, so ASan and UBSan watch every input). One target per input a process
# reads: world files (YAML, images), layout files, .fll engines, the learner's graph and
# store files, and each node's message handlers. Each is also a short ctest (label fuzz):
# a few seconds from its corpus test/fuzz/corpus/<target>/ (seeds and the inputs of crashes
# found and fixed, kept as regression cases). tools/fuzz runs them for long.
if(NOT MARBLEBOT_FUZZ)
  return()
endif()

set(MARBLEBOT_FUZZ_SECONDS 4 CACHE STRING "seconds each fuzz target runs in ctest")
# A fixed libFuzzer seed: the suite's short runs explore the same inputs each time, so they
# check the corpus and its neighbourhood and cannot turn red by a lucky draw (a random seed
# once found a crash in a landing CI's run; tools/fuzz explores, with fresh seeds).
set(MARBLEBOT_FUZZ_SEED 1 CACHE STRING "libFuzzer -seed of the fuzz tests in ctest")

# marblebot_fuzz_target(name SOURCES ... DEPS ...): build/tests/fuzz_<name>, ctest fuzz.<name>.
function(marblebot_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  set(target fuzz_${name})
  add_executable(${target} ${ARG_SOURCES})
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE ${ARG_DEPS})
  marblebot_test_paths(${target})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  marblebot_warnings(${target})
  add_test(NAME fuzz.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:${target}>
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                   ${CMAKE_BINARY_DIR}/test-output/fuzz/${name} -max_total_time=${MARBLEBOT_FUZZ_SECONDS}
                   -seed=${MARBLEBOT_FUZZ_SEED}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 120)
endfunction()

marblebot_fuzz_target(world_yaml SOURCES world_yaml_fuzz.cc DEPS marblebot_common)
marblebot_fuzz_target(world_image SOURCES world_image_fuzz.cc DEPS marblebot_common)
marblebot_fuzz_target(world_layout SOURCES world_layout_fuzz.cc DEPS marblebot_common)
marblebot_fuzz_target(fll SOURCES fll_fuzz.cc DEPS marblebot_control PkgConfig::FUZZYLITE)
marblebot_fuzz_target(learner_graph SOURCES learner_graph_fuzz.cc DEPS marblebot_learning)
marblebot_fuzz_target(learner_store SOURCES learner_store_fuzz.cc DEPS marblebot_learning)
marblebot_fuzz_target(control_messages SOURCES control_messages_fuzz.cc
  DEPS marblebot_control marblebot_lcm_node)
marblebot_fuzz_target(perception_messages SOURCES perception_messages_fuzz.cc
  DEPS marblebot_perception_messages)
marblebot_fuzz_target(planner_messages SOURCES planner_messages_fuzz.cc
  DEPS marblebot_mission_messages)
marblebot_fuzz_target(learner_messages SOURCES learner_messages_fuzz.cc
  DEPS marblebot_learning_messages)
marblebot_fuzz_target(sim_messages SOURCES sim_messages_fuzz.cc DEPS marblebot_sim marblebot_lcm_node)

# The seeds of corpus/*_messages/ (run once; see message_seeds.cc).
add_executable(fuzz_message_seeds message_seeds.cc)
set_target_properties(fuzz_message_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
target_link_libraries(fuzz_message_seeds PRIVATE marblebot::lcmtypes)
target_include_directories(fuzz_message_seeds PRIVATE ${CMAKE_SOURCE_DIR})
marblebot_warnings(fuzz_message_seeds)
