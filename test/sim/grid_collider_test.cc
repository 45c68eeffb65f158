// The robot against the occupancy grid as one ODE geom (sim/grid_collider.h), on maps at
// 0.05 m/px like the SLAM maps it was made for: the drive tests, a wall, a single-pixel
// post, the image border, and the same outcome as the merged wall boxes.
#include "sim/grid_collider.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "sim/simulator.h"
#include "test/sim/sim_fixture.h"

namespace marblebot::sim {
namespace {

constexpr double kRes = 0.05;
constexpr int kSize = 300;  // px: 15 m square, origin at its centre

dContactGeom contactAt(double x, double y, double depth) {
  dContactGeom c{};
  c.pos[0] = x, c.pos[1] = y, c.depth = depth;
  return c;
}

// The deepest contact first (the earlier of two equally deep), then the farthest from
// those taken (the earlier of two equally far).
TEST(KeepSpreadContacts, DeepestFirstThenFarthestTiesToTheEarlier) {
  std::vector<dContactGeom> found{contactAt(0, 0, 0.01), contactAt(1, 0, 0.03),
                                  contactAt(1.1, 0, 0.02), contactAt(2, 0, 0.03),
                                  contactAt(0, 1, 0.01)};
  keepSpreadContacts(found, 3);
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0].pos[0], 1.0);  // depth 0.03 at x = 1, not the later one at x = 2
  // Farthest from (1, 0): (0, 1) at √2; then from both, (2, 0) and (0, 0) tie at 1 and
  // the earlier in the list, (2, 0), is taken.
  EXPECT_EQ(found[1].pos[1], 1.0);
  EXPECT_EQ(found[2].pos[0], 2.0);

  std::vector<dContactGeom> equal{contactAt(0, 0, 0.02), contactAt(1, 0, 0.02),
                                  contactAt(-1, 0, 0.02)};
  keepSpreadContacts(equal, 2);
  EXPECT_EQ(equal[0].pos[0], 0.0);
  EXPECT_EQ(equal[1].pos[0], 1.0);  // (1, 0) and (−1, 0) are equally far: the earlier
}

class GridColliderTest : public marblebot::testing::SimWorldTest {
 protected:
  // A 15 m walled square at 0.05 m/px (walls 2 px) with extra occupied pixels at world
  // points; border = false leaves the image's edge free (outside the image is wall).
  World world(const std::vector<Vec2>& posts = {}, bool border = true, double wall_x = 0.0,
              double heading = 0.0) {
    cv::Mat image(kSize, kSize, CV_8U, cv::Scalar(254));
    if (border) cv::rectangle(image, cv::Rect(0, 0, kSize, kSize), cv::Scalar(0), 2);
    const double half = 0.5 * kSize * kRes;
    auto pixel = [&](const Vec2& p) {
      return cv::Point(static_cast<int>(std::floor((p.x() + half) / kRes)),
                       static_cast<int>(std::floor((half - p.y()) / kRes)));
    };
    for (const Vec2& p : posts) image.at<std::uint8_t>(pixel(p)) = 0;
    if (wall_x != 0.0) {
      const int col = pixel({wall_x, 0}).x;
      cv::line(image, {col, 0}, {col, kSize - 1}, cv::Scalar(0), 1);
    }
    cv::imwrite(path("grid.png"), image);
    return loadWorld(
        writeText("grid.yaml", "image: grid.png\nresolution: 0.05\norigin: [" +
                                   std::to_string(-half) + ", " + std::to_string(-half) +
                                   ", 0.0]\nwall_height: 2.0\nrobot: { start: [0.0, 0.0, " +
                                   std::to_string(heading) + "] }\nmarbles: { count: 0 }\n"));
  }

  static SimConfig config(bool grid = true) {
    SimConfig c = quietConfig();
    c.physics.grid_collider = grid;
    return c;
  }

  static void hold(Simulator& sim, DriveCommand command, double seconds) {
    const auto steps = std::lround(seconds / sim.config().physics.step);
    for (long i = 0; i < steps; ++i) {
      sim.command(command);
      sim.step();
    }
  }
};

TEST_F(GridColliderTest, OneGeomForAllWalls) {
  Simulator sim(world(), config(), 1);
  EXPECT_EQ(sim.physics().wallBoxCount(), 0u);
  Simulator boxes(world(), config(false), 1);
  EXPECT_GT(boxes.physics().wallBoxCount(), 4u);
}

TEST_F(GridColliderTest, OneMetrePerSecondForFiveSecondsIsFiveMetres) {
  Simulator sim(world(), config(), 1);
  hold(sim, {1.0, 0.0}, 5.0);
  hold(sim, {0.0, 0.0}, 1.5);
  const Pose2D p = sim.truePose();
  EXPECT_NEAR(p.x, 5.0, 0.1);  // ± 2 %
  EXPECT_NEAR(p.y, 0.0, 0.02);
  EXPECT_NEAR(p.theta, 0.0, 0.01);
  EXPECT_EQ(sim.wallCollisions(), 0);
}

TEST_F(GridColliderTest, SpinInPlaceFullTurnComesBack) {
  Simulator sim(world(), config(), 1);
  hold(sim, {0.0, 1.0}, 2.0 * std::numbers::pi);
  hold(sim, {0.0, 0.0}, 1.5);
  const Pose2D p = sim.truePose();
  EXPECT_NEAR(std::abs(wrapAngle(p.theta)), 0.0, 3.0 * std::numbers::pi / 180.0);
  EXPECT_NEAR(p.x, 0.0, 0.02);
  EXPECT_NEAR(p.y, 0.0, 0.02);
  EXPECT_EQ(sim.wallCollisions(), 0);
}

TEST_F(GridColliderTest, DrivingIntoAWallIsOneCollisionAndStopsAtIt) {
  // A one-pixel wall whose west face is at x = 2.9 m; the chassis front is 0.2225 m ahead
  // of the centre.
  Simulator sim(world({}, true, 2.9), config(), 1);
  hold(sim, {0.8, 0.0}, 6.0);
  EXPECT_EQ(sim.wallCollisions(), 1);
  EXPECT_LT(sim.truePose().x, 2.9 - 0.2225 + 0.01);
  EXPECT_GT(sim.truePose().x, 2.9 - 0.2225 - 0.05);
  EXPECT_LT(sim.physics().tilt(), 0.3);
}

// The border's inner faces 7.4 m away on every side: heading east, north, west or south
// the robot stops the same distance short of the face, each time with one collision (the
// grid is looked up in a window around the chassis, which must reach past it on every
// side).
TEST_F(GridColliderTest, EveryWayIntoTheBorderStopsTheSameDistanceShort) {
  const double face = 7.5 - 2 * kRes;
  for (int quarter = 0; quarter < 4; ++quarter) {
    SCOPED_TRACE(::testing::Message() << "heading " << 90 * quarter << " degrees");
    const double heading = 0.5 * std::numbers::pi * quarter;
    Simulator sim(world({}, true, 0.0, heading), config(), 1);
    hold(sim, {1.0, 0.0}, 10.0);
    EXPECT_EQ(sim.wallCollisions(), 1);
    const Pose2D p = sim.truePose();
    const double along = p.x * std::cos(heading) + p.y * std::sin(heading);
    EXPECT_LT(along, face - 0.2225 + 0.01);
    EXPECT_GT(along, face - 0.2225 - 0.05);
  }
}

TEST_F(GridColliderTest, ASinglePixelPostStopsTheRobot) {
  // A 5 cm post 2 m ahead on the robot's centre line: the robot does not pass it.
  Simulator sim(world({{2.0, 0.0}}), config(), 1);
  hold(sim, {0.5, 0.0}, 8.0);
  EXPECT_EQ(sim.wallCollisions(), 1);
  EXPECT_LT(sim.truePose().x, 2.0 - 0.2225 + 0.01);
  EXPECT_GT(sim.truePose().x, 2.0 - 0.2225 - 0.1);
}

TEST_F(GridColliderTest, APostBesideThePathIsNotTouched) {
  // 0.5 m to the side: beyond the wheels' outer faces (0.195 m), so no contact.
  Simulator sim(world({{2.0, 0.5}}), config(), 1);
  hold(sim, {0.5, 0.0}, 8.0);
  EXPECT_EQ(sim.wallCollisions(), 0);
  EXPECT_GT(sim.truePose().x, 3.5);
}

TEST_F(GridColliderTest, OutsideTheImageIsWall) {
  // No wall drawn: the image's east edge at x = 7.5 m stops the robot all the same.
  Simulator sim(world({}, false), config(), 1);
  hold(sim, {1.0, 0.0}, 10.0);
  EXPECT_EQ(sim.wallCollisions(), 1);
  EXPECT_LT(sim.truePose().x, 7.5 - 0.2225 + 0.01);
  EXPECT_GT(sim.truePose().x, 7.5 - 0.2225 - 0.05);
}

TEST_F(GridColliderTest, EndsWhereTheWallBoxesEnd) {
  // Into a wall at an angle and along it: the grid and the merged boxes give one outcome.
  auto run = [&](bool grid) {
    Simulator sim(world({{1.5, 0.3}, {1.55, 0.3}}, true, 3.0), config(grid), 1);
    hold(sim, {0.8, 0.3}, 8.0);
    return std::pair{sim.truePose(), sim.wallCollisions()};
  };
  const auto [grid_pose, grid_hits] = run(true);
  const auto [box_pose, box_hits] = run(false);
  EXPECT_EQ(grid_hits, box_hits);
  EXPECT_NEAR(grid_pose.x, box_pose.x, 0.02);
  EXPECT_NEAR(grid_pose.y, box_pose.y, 0.02);
  EXPECT_NEAR(grid_pose.theta, box_pose.theta, 0.03);
}

TEST(GridCells, TheWindowIsCoveredExactlyByItsRectangles) {
  ensureOde();
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    const int w = 20 + static_cast<int>(rng() % 20), h = 20 + static_cast<int>(rng() % 20);
    std::vector<Cell> cells(static_cast<std::size_t>(w) * h);
    for (auto& c : cells) {
      const auto u = rng() % 100;
      c = u < 30 ? Cell::kOccupied : (u < 35 ? Cell::kUnknown : Cell::kFree);
    }
    const GridMap grid(w, h, 0.1, Vec2{-1.0, -1.0}, cells);
    const GridCollider collider(grid, 2.0, nullptr);
    // A window reaching 3 cells past the image on the west and south, from row h / 3 (its
    // north edge inside the image) and column w / 2 (its east edge inside).
    const int top = h / 3;
    const double x0 = -1.25, y0 = -1.25, x1 = -1.0 + 0.1 * (w / 2) - 0.01,
                 y1 = -1.0 + 0.1 * (h - top) - 0.01;
    std::map<std::pair<int, int>, int> cover;
    for (const CellRect& r : collider.cellsUnder(x0, y0, x1, y1)) {
      for (int row = r.row; row < r.row + r.rows; ++row) {
        for (int col = r.col; col < r.col + r.cols; ++col) ++cover[{col, row}];
      }
    }
    for (int row = top; row < h + 3; ++row) {
      for (int col = -3; col < w / 2; ++col) {
        const bool wall = grid.at(Pixel{col, row}) == Cell::kOccupied;
        const auto it = cover.find({col, row});
        const int n = it == cover.end() ? 0 : it->second;
        ASSERT_EQ(n, wall ? 1 : 0) << "trial " << trial << " cell " << col << "," << row;
      }
    }
    EXPECT_EQ(cover.size(), [&] {
      std::size_t walls = 0;
      for (int row = top; row < h + 3; ++row) {
        for (int col = -3; col < w / 2; ++col) walls += grid.at(Pixel{col, row}) == Cell::kOccupied;
      }
      return walls;
    }());
  }
}

}  // namespace
}  // namespace marblebot::sim
