#pragma once
// Where a test finds the source tree, ../shared and the build's bin/ folder. Every test
// file sees this header (-include, cmake/Warnings.cmake); the paths themselves are in one
// file written at configure time (test_paths.cc.in). As -D flags on every test file they
// named the clone's absolute path, so a fresh clone (CI) missed ccache on every test file;
// now only that one file differs between clones.
namespace marblebot::test_paths {
extern const char* const kSourceDir;
extern const char* const kSharedDir;
extern const char* const kBinDir;
}  // namespace marblebot::test_paths

#define MARBLEBOT_SOURCE_DIR (::marblebot::test_paths::kSourceDir)
#define MARBLEBOT_SHARED_DIR (::marblebot::test_paths::kSharedDir)
#define MARBLEBOT_BIN_DIR (::marblebot::test_paths::kBinDir)
