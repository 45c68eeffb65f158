// Charts through tools/plot (gnuplot): a good plot writes its PNG and says so; commands
// gnuplot refuses say false, and the run goes on.
#include "common/plot.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "test/common/world_fixture.h"

namespace marblebot {
namespace {

class PlotTest : public testing::TempWorldDir {};

TEST_F(PlotTest, AGoodPlotWritesItsPngAndABadOneSaysFalse) {
  const std::string good = path("good.png"), bad = path("bad.png");
  ASSERT_TRUE(plotPng(good, "plot x*x title 'x²'\n", "320,200"));
  ASSERT_TRUE(std::filesystem::exists(good));
  EXPECT_GT(std::filesystem::file_size(good), 100u);
  EXPECT_FALSE(plotPng(bad, "plot nonsense_function((\n", "320,200"));
}

}  // namespace
}  // namespace marblebot
