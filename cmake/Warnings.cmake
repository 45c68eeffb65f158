# Warnings on, and errors, for project code only.
function(marblebot_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                           -Wnon-virtual-dtor -Werror)
endfunction()

# marblebot_library(name SOURCES ... DEPS ...): a part's plain C++ library.
function(marblebot_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
  marblebot_warnings(${name})
endfunction()

# marblebot_executable(name SOURCES ... DEPS ...): lands in build/bin/.
function(marblebot_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  marblebot_warnings(${name})
endfunction()

# marblebot_test(name SOURCES ... DEPS ...): a gtest binary registered with ctest.
function(marblebot_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  marblebot_test_paths(${name})
  marblebot_warnings(${name})
  math(EXPR discovery_timeout "30 * ${MARBLEBOT_TIMEOUT_SCALE}")
  math(EXPR test_timeout "120 * ${MARBLEBOT_TIMEOUT_SCALE}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                       DISCOVERY_TIMEOUT ${discovery_timeout} PROPERTIES TIMEOUT ${test_timeout})
endfunction()

# marblebot_test_paths(target): MARBLEBOT_SOURCE_DIR, MARBLEBOT_SHARED_DIR and
# MARBLEBOT_BIN_DIR for a test (test/support/test_paths.h). The absolute paths live in one
# generated file, not in every test file's flags: a fresh clone then misses ccache on that
# one file only (docs/testing.md, "CI").
function(marblebot_test_paths target)
  if(NOT TARGET marblebot_test_paths)
    configure_file(${CMAKE_SOURCE_DIR}/test/support/test_paths.cc.in
                   ${CMAKE_BINARY_DIR}/test_paths.cc @ONLY)
    add_library(marblebot_test_paths STATIC ${CMAKE_BINARY_DIR}/test_paths.cc)
    target_include_directories(marblebot_test_paths PRIVATE ${CMAKE_SOURCE_DIR})
    marblebot_warnings(marblebot_test_paths)
  endif()
  target_link_libraries(${target} PRIVATE marblebot_test_paths)
  target_compile_options(${target} PRIVATE -include ${CMAKE_SOURCE_DIR}/test/support/test_paths.h)
endfunction()
