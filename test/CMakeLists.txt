# Tests mirror the source layout: test/<part>/ for unit tests, test/integration/ for
# multi-process tests over real LCM (always run through test/netns-run), test/fuzz/ for the
# libFuzzer targets (built with MARBLEBOT_FUZZ, cmake/Sanitizers.cmake).
foreach(part common lcmtypes sim perception control planning learning tools integration fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
