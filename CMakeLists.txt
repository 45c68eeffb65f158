cmake_minimum_required(VERSION 3.25)
project(marblebot VERSION 0.1.0 LANGUAGES C CXX)

# One build for everything. Every executable lands in build/bin/.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# Debug info names files relative to the source tree, not by this clone's absolute path.
# Besides, ccache (base_dir /work) then leaves the build folder out of its hash: without
# this, a fresh clone (CI) missed the cache on every file, as -g records the folder.
add_compile_options(-fdebug-prefix-map=${CMAKE_SOURCE_DIR}=.)

# Where the shared reference data lives (reference worlds, tests skip without it).
get_filename_component(MARBLEBOT_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared ABSOLUTE)

include(cmake/Dependencies.cmake)
include(cmake/Warnings.cmake)
include(cmake/LcmTypes.cmake)
include(cmake/Sanitizers.cmake)

enable_testing()
include(GoogleTest)

add_subdirectory(lcmtypes)
add_subdirectory(common)
add_subdirectory(sim)
add_subdirectory(perception)
add_subdirectory(control)
add_subdirectory(planning)
add_subdirectory(learning)
add_subdirectory(tools)
add_subdirectory(test)
