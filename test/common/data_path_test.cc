// common/data_path.h: data files are found relative to the executable (this test binary
// lives in build/tests, inside the source tree) or in $MARBLEBOT_DATA_DIR, never through
// a source path compiled into the library.
#include "common/data_path.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "common/input_error.h"

namespace marblebot {
namespace {
namespace fs = std::filesystem;

TEST(DataPath, FindsTheSourceTreeBesideTheBuildTree) {
  ::unsetenv("MARBLEBOT_DATA_DIR");
  const auto engine = findDataFile("control/obstacle_goal.fll");
  ASSERT_TRUE(engine.has_value()) << "build/tests/../../control/obstacle_goal.fll";
  EXPECT_TRUE(
      fs::equivalent(*engine, fs::path(MARBLEBOT_SOURCE_DIR) / "control/obstacle_goal.fll"));
  EXPECT_EQ(dataFile("worlds/bigworld.yaml"), fs::path(*findDataFile("worlds/bigworld.yaml")));
  EXPECT_EQ(executableDir().filename(), "tests");
}

TEST(DataPath, TheEnvironmentComesFirstAndAMissingFileNamesItself) {
  const fs::path dir = fs::temp_directory_path() / ("marblebot_data_" + std::to_string(::getpid()));
  fs::create_directories(dir / "control");
  std::ofstream(dir / "control/obstacle_goal.fll") << "Engine: x\n";
  ::setenv("MARBLEBOT_DATA_DIR", dir.c_str(), 1);
  EXPECT_EQ(findDataFile("control/obstacle_goal.fll"),
            (dir / "control/obstacle_goal.fll").string());
  EXPECT_EQ(dataSearchPath().front(), dir);
  try {
    dataFile("no/such.file");
    FAIL() << "a missing data file is an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "no/such.file");
    EXPECT_NE(std::string(e.what()).find(dir.string()), std::string::npos) << e.what();
  }
  ::unsetenv("MARBLEBOT_DATA_DIR");
  fs::remove_all(dir);
}

TEST(DataPath, SharedDataSitsBesideTheProject) {
  ::unsetenv("MARBLEBOT_SHARED_DIR");
  const fs::path expected = fs::path(MARBLEBOT_SHARED_DIR) / "reference-worlds/README.md";
  if (!fs::exists(expected)) GTEST_SKIP() << "no ../shared beside the project";
  const auto found = findSharedFile("reference-worlds/README.md");
  ASSERT_TRUE(found.has_value());
  EXPECT_TRUE(fs::equivalent(*found, expected));
}

}  // namespace
}  // namespace marblebot
