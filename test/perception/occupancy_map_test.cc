#include "perception/occupancy_map.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <opencv2/imgcodecs.hpp>

#include "synthetic.h"

namespace marblebot::perception {
namespace {

using testing::makeScan;
using testing::SyntheticWorld;

OccupancyConfig smallGrid() {
  OccupancyConfig c;
  c.resolution = 0.1;
  c.origin = Vec2(-5, -5);
  c.width = 100;
  c.height = 100;
  return c;
}

SyntheticWorld room() {
  return {{{{-3, -3}, {3, -3}}, {{3, -3}, {3, 3}}, {{3, 3}, {-3, 3}}, {{-3, 3}, {-3, -3}}}, {}};
}

TEST(OccupancyMap, WallsOccupiedInteriorFreeOutsideUnknown) {
  OccupancyMap map(smallGrid());
  for (double th : {0.0, 2.0, -2.0, 3.1}) {
    const Pose2D pose{0.5, -0.5, th};
    for (unsigned k = 0; k < 5; ++k) map.integrate(makeScan(room(), pose, 0.01, k), pose);
  }
  int col = 0, row = 0;
  ASSERT_TRUE(map.cellOf(Vec2(3.0 + 0.02, 0.5), &col, &row));
  EXPECT_EQ(map.classify(col, row), 1);
  ASSERT_TRUE(map.cellOf(Vec2(1.0, 1.0), &col, &row));
  EXPECT_EQ(map.classify(col, row), 0);
  ASSERT_TRUE(map.cellOf(Vec2(4.2, 4.2), &col, &row));
  EXPECT_EQ(map.classify(col, row), -1);
  // Row 0 is the south edge (origin y = -5, 0.1 m cells), so rows count northwards: the
  // wall y = -3 lies on the boundary of rows 19 and 20, and y = -3.02, just south of it,
  // is row 19; the wall y = +3 is on the boundary of rows 79 and 80.
  ASSERT_TRUE(map.cellOf(Vec2(0.0, -3.0 - 0.02), &col, &row));
  EXPECT_EQ(row, 19);
  EXPECT_EQ(col, 50);
  int north_col = 0, north_row = 0;
  ASSERT_TRUE(map.cellOf(Vec2(0.0, 3.0 + 0.02), &north_col, &north_row));
  EXPECT_EQ(north_row, 80);
  EXPECT_EQ(map.classify(north_col, north_row), 1);
  const auto percent = map.toPercent();
  EXPECT_GT(percent[static_cast<std::size_t>(row) * 100 + col], 65);
}

TEST(OccupancyMap, WritesMapServerPngAndYaml) {
  OccupancyMap map(smallGrid());
  for (int k = 0; k < 5; ++k) map.integrate(makeScan(room(), Pose2D{}, 0.0), Pose2D{});
  const auto dir = std::filesystem::temp_directory_path() / "marblebot_map_test";
  std::filesystem::create_directories(dir);
  const std::string stem = (dir / "map").string();
  map.write(stem);
  const YAML::Node yaml = YAML::LoadFile(stem + ".yaml");
  EXPECT_EQ(yaml["image"].as<std::string>(), "map.png");
  EXPECT_DOUBLE_EQ(yaml["resolution"].as<double>(), 0.1);
  EXPECT_DOUBLE_EQ(yaml["origin"][0].as<double>(), -5.0);
  const cv::Mat png = cv::imread(stem + ".png", cv::IMREAD_GRAYSCALE);
  ASSERT_EQ(png.rows, 100);
  // The wall x = 3 ahead of the robot, at y = 0.05: image row 49 (north up), column 79 or 80
  // (the wall lies on the cell boundary).
  EXPECT_EQ(std::min(png.at<std::uint8_t>(49, 79), png.at<std::uint8_t>(49, 80)), 0);
  EXPECT_EQ(png.at<std::uint8_t>(49, 60), 254);
  EXPECT_EQ(png.at<std::uint8_t>(0, 0), 205);
  std::filesystem::remove_all(dir);
}

// Beams that leave the map update only the cells inside it: a cell index past the east
// edge must not wrap into the next row's west end (which no beam from here reaches).
TEST(OccupancyMap, BeamsLeavingTheMapTouchOnlyCellsInside) {
  OccupancyMap map(smallGrid());
  const Pose2D robot{4.5, 0.0, 0.0};  // 0.5 m from the east edge, looking east, open view
  map.integrate(makeScan({}, robot), robot);
  int col = 0, row = 0;
  ASSERT_TRUE(map.cellOf(Vec2(4.85, 0.05), &col, &row));
  EXPECT_TRUE(map.known(col, row));  // the beams do clear the cells before the edge
  for (int r = 0; r < map.height(); ++r)
    for (int c = 0; c < 20; ++c) EXPECT_FALSE(map.known(c, r)) << c << " " << r;
}

// A wall beyond the map's west edge: the beams that hit it are cut at the edge, and the
// cell where they leave the map is crossed, not hit (column 0 is inside the map, so this is
// the edge where marking the cut end would show).
TEST(OccupancyMap, AHitBeyondTheEdgeMarksNoCellOccupied) {
  OccupancyMap map(smallGrid());
  const SyntheticWorld beyond{{{{-6, -8}, {-6, 8}}}, {}};
  const Pose2D robot{-4.5, 0.05, M_PI};  // 0.5 m from the west edge, looking west
  for (unsigned k = 0; k < 5; ++k) map.integrate(makeScan(beyond, robot, 0.0, k), robot);
  int col = 0, row = 0;
  ASSERT_TRUE(map.cellOf(Vec2(-4.95, 0.05), &col, &row));
  EXPECT_EQ(map.classify(col, row), 0);  // crossed: free
  for (int r = 0; r < map.height(); ++r)
    for (int c = 0; c < map.width(); ++c) ASSERT_NE(map.classify(c, r), 1) << c << " " << r;
}

// The map's cells are [0, width) × [0, height): a point just past the east or north edge
// has no cell, one just inside has the last.
TEST(OccupancyMap, CellsEndAtTheFarEdges) {
  const OccupancyMap map(smallGrid());  // x and y in [-5, 5)
  int col = -1, row = -1;
  ASSERT_TRUE(map.cellOf(Vec2(4.98, 4.98), &col, &row));
  EXPECT_EQ(col, 99);
  EXPECT_EQ(row, 99);
  EXPECT_FALSE(map.cellOf(Vec2(5.02, 0.0), &col, &row));
  EXPECT_FALSE(map.cellOf(Vec2(0.0, 5.02), &col, &row));
  EXPECT_FALSE(map.cellOf(Vec2(-5.02, 0.0), &col, &row));
}

// A garbage pose far away (found by fuzz_perception_messages: x = 2.7e155 m) touches no
// cell, and its beams' coordinates are never converted to int unclipped (undefined; UBSan
// in build-asan), nor walked cell by cell.
TEST(OccupancyMap, ARobotFarOutsideTouchesNothing) {
  OccupancyMap map(smallGrid());
  for (const Pose2D robot : {Pose2D{2.7e155, 0.0, 0.0}, Pose2D{0.0, -1e300, 1.0}}) {
    map.integrate(makeScan({}, robot), robot);
  }
  for (int r = 0; r < map.height(); ++r)
    for (int c = 0; c < map.width(); ++c) ASSERT_FALSE(map.known(c, r)) << c << " " << r;
}

// A beam from very far outside (a garbage pose 1e9 m west and a scan whose range_max lets
// the beam reach the map) is cut to the map before its cells are walked: it clears the row
// it crosses, and no coordinate past an int is walked.
TEST(OccupancyMap, ABeamFromVeryFarOutsideIsCutToTheMapFirst) {
  OccupancyMap map(smallGrid());  // x in [-5, 5)
  const Pose2D robot{-1e9, 0.05, 0.0};
  Scan scan = makeScan({}, robot);
  scan.angle_min = 0.0;
  scan.range_max = 3e9;
  scan.ranges.assign({std::numeric_limits<float>::infinity()});
  map.integrate(scan, robot);
  int col = 0, row = 0;
  for (const double x : {-4.95, 0.05, 4.95}) {
    ASSERT_TRUE(map.cellOf(Vec2(x, 0.05), &col, &row));
    EXPECT_TRUE(map.known(col, row)) << x;
  }
}

// The same cut when only one end is far outside: a hit inside the map from a garbage pose
// 1e9 m west marks its cell occupied and clears the row west of it; a hit 1e9 m east of a
// robot inside clears the row east of it and marks nothing occupied (its end is outside).
TEST(OccupancyMap, ABeamWithOneEndVeryFarOutsideIsCutToTheMapToo) {
  // One beam east, returning 1e9 m away (to the float's 64 m step).
  const auto oneBeamEast = [](const Pose2D& robot) {
    Scan scan = makeScan({}, robot);
    scan.angle_min = 0.0;
    scan.range_max = 3e9;
    scan.ranges.assign({1e9f});
    return scan;
  };
  int col = 0, row = 0;
  {
    OccupancyMap map(smallGrid());  // x in [-5, 5)
    const Pose2D robot{-1e9, 0.05, 0.0};
    map.integrate(oneBeamEast(robot), robot);  // to x = 0.2 m: inside
    int occupied = 0, hit_col = -1;
    ASSERT_TRUE(map.cellOf(Vec2(-4.95, 0.05), &col, &row));
    for (int c = 0; c < map.width(); ++c) {
      if (map.known(c, row) && map.logOdds(c, row) > 0.0) ++occupied, hit_col = c;
    }
    EXPECT_EQ(occupied, 1);
    EXPECT_GT(hit_col, map.width() / 2 - 5) << "near x = 0.2 m";
    EXPECT_TRUE(map.known(col, row) && map.logOdds(col, row) < 0.0) << "crossed on the way in";
  }
  {
    OccupancyMap map(smallGrid());
    const Pose2D robot{0.05, 0.05, 0.0};
    map.integrate(oneBeamEast(robot), robot);
    ASSERT_TRUE(map.cellOf(Vec2(4.95, 0.05), &col, &row));
    EXPECT_TRUE(map.known(col, row) && map.logOdds(col, row) < 0.0) << "crossed on the way out";
    for (int r = 0; r < map.height(); ++r) {
      for (int c = 0; c < map.width(); ++c) {
        ASSERT_FALSE(map.known(c, r) && map.logOdds(c, r) > 0.0) << c << " " << r;
      }
    }
  }
}

// A sweep whose range_max is not finite (a garbage scan given to the map directly; the
// pipeline refuses such a scan) gives its no-return beams no end: they are left out, and the
// map is untouched.
TEST(OccupancyMap, ABeamWithNoFiniteEndTouchesNothing) {
  OccupancyMap map(smallGrid());
  const Pose2D robot{0.05, 0.05, 0.3};
  Scan scan = makeScan({}, robot);
  scan.range_max = std::numeric_limits<double>::infinity();
  map.integrate(scan, robot);
  for (int r = 0; r < map.height(); ++r) {
    for (int c = 0; c < map.width(); ++c) ASSERT_FALSE(map.known(c, r)) << c << " " << r;
  }
}

// A beam that starts outside the map and enters it clears the cells it crosses inside.
TEST(OccupancyMap, BeamsFromOutsideClearTheCellsInside) {
  OccupancyMap map(smallGrid());
  const Pose2D robot{-5.5, 0.05, 0.0};  // 0.5 m west of the map, looking east, open view
  map.integrate(makeScan({}, robot), robot);
  int col = 0, row = 0;
  ASSERT_TRUE(map.cellOf(Vec2(-4.95, 0.05), &col, &row));
  EXPECT_TRUE(map.known(col, row));
  ASSERT_TRUE(map.cellOf(Vec2(-3.0, 0.05), &col, &row));
  EXPECT_TRUE(map.known(col, row));
  // The sensor 0.5 m outside (0.2 m ahead of the robot): the 10 m beams reach 4.5 m, and
  // the map is cleared that far (some cell of the column, or row, at 4.3 m; the beams
  // fan out 2.3 cm of y apart per metre).
  OccupancyMap east(smallGrid());
  const Pose2D west_of{-5.7, 0.05, 0.0};
  east.integrate(makeScan({}, west_of), west_of);
  ASSERT_TRUE(east.cellOf(Vec2(4.3, 0.05), &col, &row));
  bool column_known = false;
  for (int r = 0; r < east.height(); ++r) column_known |= east.known(col, r);
  EXPECT_TRUE(column_known) << "up to the beams' end";
  OccupancyMap north(smallGrid());  // the same from the south, looking north
  const Pose2D south_of{0.05, -5.7, M_PI / 2};
  north.integrate(makeScan({}, south_of), south_of);
  ASSERT_TRUE(north.cellOf(Vec2(0.05, 4.3), &col, &row));
  bool row_known = false;
  for (int c = 0; c < north.width(); ++c) row_known |= north.known(c, row);
  EXPECT_TRUE(row_known) << "up to the beams' end";
}

// Only the scan's own beams are integrated: a scan of one beam east, whose vector still
// holds a second range past its end (capacity 2, size 1), touches nothing to the north,
// where that second beam would point.
TEST(OccupancyMap, OnlyTheScansBeamsAreIntegrated) {
  OccupancyMap map(smallGrid());
  Scan scan = makeScan({}, Pose2D{});
  scan.angle_min = 0.0;
  scan.angle_increment = M_PI / 2;
  scan.ranges.assign({2.0, 2.0});
  scan.ranges.pop_back();
  map.integrate(scan, Pose2D{});
  int col = 0, row = 0;
  ASSERT_TRUE(map.cellOf(Vec2(1.0, 0.05), &col, &row));
  EXPECT_TRUE(map.known(col, row)) << "the beam east";
  const Vec2 sensor = scan.mount;  // 0.2 m ahead of the robot
  ASSERT_TRUE(map.cellOf(sensor + Vec2(0.05, 1.0), &col, &row));
  EXPECT_FALSE(map.known(col, row)) << "no beam north";
}

TEST(OccupancyMap, NoReturnBeamsClearToMaxRange) {
  OccupancyMap map(smallGrid());
  const Scan scan = makeScan({}, Pose2D{});
  for (int k = 0; k < 5; ++k) map.integrate(scan, Pose2D{});
  int col = 0, row = 0;
  ASSERT_TRUE(map.cellOf(Vec2(4.5, 0.0), &col, &row));
  EXPECT_EQ(map.classify(col, row), 0);
}

}  // namespace
}  // namespace marblebot::perception
