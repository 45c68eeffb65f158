// How many marbles fit (common/marble_capacity.h) and the loader's refusal saying so.
#include "common/marble_capacity.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/input_error.h"
#include "common/wall_distance.h"
#include "common/world.h"
#include "test/common/world_fixture.h"

namespace marblebot {
namespace {

class MarbleCapacityTest : public testing::TempWorldDir {
 protected:
  std::string arenaWorld(int count) {
    return writeText("arena.yaml", "image: " + std::string(MARBLEBOT_SOURCE_DIR) +
                                       "/worlds/arena.png\nresolution: 0.05\n"
                                       "origin: [-2.1, -1.6, 0.0]\n"
                                       "robot: { start: [-1.5, 0.0, 0.0] }\n"
                                       "marbles: { count: " +
                                       std::to_string(count) + ", radius: 0.5 }\n");
  }
};

// Every packed marble is clear of walls, of the start and of the others, checked apart
// from the packing: the distance to walls exactly, the rest by plain geometry.
void expectValidPacking(const GridMap& grid, const MarbleFit& fit,
                        const std::vector<Vec2>& packed) {
  for (std::size_t i = 0; i < packed.size(); ++i) {
    ASSERT_GT(distanceToObstacle(grid, packed[i], 2.0), fit.radius) << "marble " << i;
    ASSERT_GT((packed[i] - fit.start).norm(), fit.radius + fit.start_keepout);
    for (std::size_t j = 0; j < i; ++j) ASSERT_GT((packed[i] - packed[j]).norm(), 2 * fit.radius);
  }
}

TEST_F(MarbleCapacityTest, ARoomOffTheOriginLatticeHoldsOne) {
  // 0.05 m/px: a 1.5 m square room (x 0.1..1.6 m) beside a 0.8 m wide bay with the start.
  // A marble centre fits only in x 0.601..0.999 m; lattice points from the origin at
  // 0.5, 1.501, 2.502 m all miss it (the old check found room for none).
  cv::Mat image(34, 68, CV_8U, cv::Scalar(0));
  image(cv::Rect(2, 2, 30, 30)).setTo(254);
  image(cv::Rect(34, 2, 16, 30)).setTo(254);
  image(cv::Rect(32, 14, 2, 8)).setTo(254);  // a doorway between them
  cv::imwrite(path("bay.png"), image);
  const std::string file =
      writeText("bay.yaml",
                "image: bay.png\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\n"
                "robot: { start: [2.1, 0.85, 0.0] }\nmarbles: { count: 1, radius: 0.5 }\n");
  const World world = loadWorld(file);
  const auto packed = packMarbles(world.grid, marbleFit(world));
  ASSERT_EQ(packed.size(), 1u);
  EXPECT_GT(packed[0].x(), 0.6);
  EXPECT_LT(packed[0].x(), 1.0);
  expectValidPacking(world.grid, marbleFit(world), packed);
}

TEST_F(MarbleCapacityTest, TheArenaTakesAsManyAsFitAndRefusesOneMore) {
  // 4 x 3 m inside: centres in x -1.499..1.499 and y -0.999..0.999 m, 1.001 m apart. The
  // greedy packing staggers three rows (3, 2, 3) around the start's keep-out at (-1.5, 0):
  // 8. (The old lattice from the origin found 5.)
  const World one = loadWorld(arenaWorld(1));
  const auto packed = packMarbles(one.grid, marbleFit(one));
  expectValidPacking(one.grid, marbleFit(one), packed);
  const int fit = static_cast<int>(packed.size());
  EXPECT_EQ(fit, 8);
  for (int n = 1; n <= fit; ++n) EXPECT_NO_THROW(loadWorld(arenaWorld(n))) << n << " marbles";
  const std::string file = arenaWorld(fit + 1);
  try {
    loadWorld(file);
    FAIL() << "loaded " << fit + 1 << " marbles";
  } catch (const InputError& e) {
    testing::expectInputError(e, file, "marbles.count",
                              std::to_string(fit + 1) +
                                  " marbles of radius 0.5 m do not fit in the free space (" +
                                  std::to_string(fit) + " fit)");
  }
}

TEST_F(MarbleCapacityTest, ThePackingOfTheClutteredWorldIsValid) {
  const World world = loadWorld(std::string(MARBLEBOT_SOURCE_DIR) + "/worlds/cluttered.yaml");
  const MarbleFit fit = marbleFit(world);
  const auto packed = packMarbles(world.grid, fit);
  EXPECT_GT(packed.size(), 1000u);  // 2,500 m² of floor, most of it open
  expectValidPacking(world.grid, fit, packed);
}

}  // namespace
}  // namespace marblebot
