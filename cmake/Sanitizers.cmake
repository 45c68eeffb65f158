# Sanitizer and fuzzing builds (docs/testing.md, "Sanitizers and fuzzing").
#
# MARBLEBOT_SANITIZE: a -fsanitize= list for every project target, e.g. "address,undefined"
#   (build-asan) or "thread" (build-tsan). Errors abort the test that found them
#   (-fno-sanitize-recover), so a sanitizer finding fails ctest instead of scrolling by.
# MARBLEBOT_FUZZ: builds the libFuzzer targets of test/fuzz/ (clang only) and registers a
#   short smoke run of each with ctest (label fuzz). Project code is then compiled with
#   -fsanitize=fuzzer-no-link so libFuzzer sees its coverage; the unit and integration
#   tests in the same tree run unchanged.
set(MARBLEBOT_SANITIZE "" CACHE STRING "-fsanitize= list for every project target (empty: none)")
option(MARBLEBOT_FUZZ "build the libFuzzer targets of test/fuzz (clang)" OFF)
# Sanitized code runs several times slower (ASan + UBSan at -O1, TSan more): every test's
# time bound (ctest TIMEOUT, test/netns-run --timeout) is multiplied by this in such a tree.
# tools/sanitize sets it; the factor is measured in docs/benchmarks.md.
set(MARBLEBOT_TIMEOUT_SCALE 1 CACHE STRING "factor on every test's time bound (sanitizer trees)")
# The realtime stack tests pace the simulator at this many times the wall clock (issue 13:
# 4). Timeouts cannot help a realtime run: nodes slowed 2-5x by ASan fall behind the clock at
# 4x and skip ticks (a quarter of perception's at smallworld, which then missed a marble), so
# tools/sanitize runs those tests at a slower clock there. Their checks are the same.
set(MARBLEBOT_REALTIME_RTF 4 CACHE STRING "simulator pace of the realtime stack tests")
# The world of integration.bus_fuzz_stack_survives. Its mission must outlast the 3 s of
# garbage: bigworld's lockstep mission takes about 18 s of wall time in build/, fiveroom's
# about 35 s under ASan, where bigworld's took 256 s, a fifth of the whole ASan test run.
# tools/sanitize sets fiveroom in build-asan; the checks are the same.
set(MARBLEBOT_BUS_FUZZ_WORLD bigworld CACHE STRING "world of the bus fuzz stack test")

# MARBLEBOT_ASSERTIONS: the C++ library's own precondition checks (-D_GLIBCXX_ASSERTIONS):
# an index past the end of a vector, array, span or string, front() of an empty one, or
# * of an empty optional aborts with the line instead of reading a neighbour's bytes.
# ASan sees a read past a whole heap block or stack array, not one that lands in a vector's
# spare capacity or in the next member of a struct; these checks see both. On in both
# sanitizer trees (build-asan, build-tsan: tools/sanitize) and in the mutation sampler's
# build (tools/mutants), off in build/, whose timings the benchmarks report.
# With them, OpenCV's own index checks in its inline code (CV_DbgAssert in cv::Mat::at,
# ptr and the like: a row or column outside the matrix throws cv::Exception): _DEBUG turns
# them on, and of the libraries we include only OpenCV's headers read it (on gcc and clang
# it does not change OpenCV's ABI guard, which looks at _GLIBCXX_DEBUG).
# docs/testing.md, "Sanitizers".
option(MARBLEBOT_ASSERTIONS "abort on the C++ library's failed preconditions (-D_GLIBCXX_ASSERTIONS, OpenCV's index checks)" OFF)
if(MARBLEBOT_ASSERTIONS)
  add_compile_definitions(_GLIBCXX_ASSERTIONS _DEBUG)
endif()

if(MARBLEBOT_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "MARBLEBOT_FUZZ needs clang (libFuzzer): configure with "
                      "-DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14")
endif()

set(marblebot_sanitize_flags)
if(MARBLEBOT_SANITIZE)
  list(APPEND marblebot_sanitize_flags -fsanitize=${MARBLEBOT_SANITIZE}
       -fno-sanitize-recover=all -fno-omit-frame-pointer)
endif()
if(MARBLEBOT_FUZZ)
  list(APPEND marblebot_sanitize_flags -fsanitize=fuzzer-no-link)
endif()
if(marblebot_sanitize_flags)
  # Everything built here, project code and its tests alike; system libraries stay as
  # Debian built them (ASan and UBSan need no instrumented dependencies; TSan would
  # report inside uninstrumented ones, which is why the TSan tree runs only the parts
  # that have threads, see tools/sanitize).
  add_compile_options(${marblebot_sanitize_flags})
  add_link_options(${marblebot_sanitize_flags})
endif()
