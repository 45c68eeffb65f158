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
  target_compile_definitions(${name} PRIVATE
    MARBLEBOT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    MARBLEBOT_SHARED_DIR="${MARBLEBOT_SHARED_DIR}"
    MARBLEBOT_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  marblebot_warnings(${name})
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 30
                       PROPERTIES TIMEOUT 120)
endfunction()
