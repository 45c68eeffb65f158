// perception::Pipeline's YAML configuration, its input checks (checkScan, checkFrame, one
// kind per defect) and its use of the sweep's own mount height.
#include "perception/pipeline.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "common/input_error.h"
#include "synthetic.h"
#include "test/common/world_fixture.h"

namespace marblebot::perception {
namespace {

namespace fs = std::filesystem;

// Each test writes its YAML into a folder of its own, removed afterwards.
class PipelineConfigFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("marblebot_pipeline_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& text) const {
    const std::string path = (dir_ / "perception.yaml").string();
    std::ofstream(path) << text;
    return path;
  }
  // Loading `text` fails with an InputError naming the file and `field`.
  void expectError(const std::string& text, const std::string& field, const std::string& words) {
    const std::string path = write(text);
    try {
      loadPipelineConfig(path);
      ADD_FAILURE() << "no error for: " << text;
    } catch (const InputError& e) {
      marblebot::testing::expectInputError(e, path, field, words);
    }
  }

  fs::path dir_;
};

TEST_F(PipelineConfigFile, EmptyFileGivesTheDefaults) {
  const PipelineConfig c = loadPipelineConfig(write("{}\n"));
  const PipelineConfig d;
  EXPECT_EQ(c.line_algorithm, d.line_algorithm);
  EXPECT_EQ(c.expected_beams, d.expected_beams);
  EXPECT_EQ(c.lines.min_points, d.lines.min_points);
  EXPECT_EQ(c.lidar.min_points, d.lidar.min_points);
  EXPECT_EQ(c.fusion.drop_misses, d.fusion.drop_misses);
  EXPECT_EQ(c.map.width, d.map.width);
  EXPECT_DOUBLE_EQ(c.lines.noise_sigma, d.lines.noise_sigma);
}

TEST_F(PipelineConfigFile, EveryKeyIsRead) {
  const PipelineConfig c = loadPipelineConfig(write(R"(line_algorithm: incremental
lidar_noise_sigma: 0.03
expected_beams: 180
expected_width: 640
expected_height: 480
lines: {theta_max: 0.004, theta_sigmas: 2.5, distance_base: 0.03, min_points: 7, min_length: 0.4,
        merge_alpha: 0.05, max_alpha_sigma: 0.04}
marbles: {sphere_radius: 0.6, lidar_min_points: 6, camera_min_inliers: 11}
fusion: {gate: 0.7, confirm_hits: 3, drop_misses: 6}
map: {resolution: 0.05, width: 300, height: 200, origin: [-7.5, -5.0]}
)"));
  EXPECT_EQ(c.line_algorithm, LineAlgorithm::kIncremental);
  EXPECT_DOUBLE_EQ(c.lines.noise_sigma, 0.03);
  EXPECT_DOUBLE_EQ(c.lidar.noise_sigma, 0.03);  // one σ for both
  EXPECT_EQ(c.expected_beams, 180);
  EXPECT_EQ(c.expected_width, 640);
  EXPECT_EQ(c.expected_height, 480);
  EXPECT_DOUBLE_EQ(c.lines.theta_max, 0.004);
  EXPECT_DOUBLE_EQ(c.lines.theta_sigmas, 2.5);
  EXPECT_DOUBLE_EQ(c.lines.distance_base, 0.03);
  EXPECT_EQ(c.lines.min_points, 7);
  EXPECT_DOUBLE_EQ(c.lines.min_length, 0.4);
  EXPECT_DOUBLE_EQ(c.lines.merge_alpha, 0.05);
  EXPECT_DOUBLE_EQ(c.lines.max_alpha_sigma, 0.04);
  EXPECT_DOUBLE_EQ(c.lidar.sphere_radius, 0.6);
  EXPECT_DOUBLE_EQ(c.camera.sphere_radius, 0.6);  // one radius for both
  EXPECT_EQ(c.lidar.min_points, 6);
  EXPECT_EQ(c.camera.min_inliers, 11);
  EXPECT_DOUBLE_EQ(c.fusion.gate, 0.7);
  EXPECT_EQ(c.fusion.confirm_hits, 3);
  EXPECT_EQ(c.fusion.drop_misses, 6);
  EXPECT_DOUBLE_EQ(c.map.resolution, 0.05);
  EXPECT_EQ(c.map.width, 300);
  EXPECT_EQ(c.map.height, 200);
  EXPECT_DOUBLE_EQ(c.map.origin.x(), -7.5);
  EXPECT_DOUBLE_EQ(c.map.origin.y(), -5.0);
}

TEST_F(PipelineConfigFile, BadValuesNameTheFileAndTheKey) {
  expectError("line_algorithm: hough\n", "line_algorithm", "incremental or split_and_merge");
  expectError("lidar_noise_sigma: -0.01\n", "lidar_noise_sigma", ">= 0");
  expectError("lidar_noise_sigma: loud\n", "lidar_noise_sigma", "expected a number");
  expectError("expected_beams: 0\n", "expected_beams", "> 0");
  expectError("lines: {min_points: many}\n", "lines.min_points", "expected a number");
  expectError("marbles: {sphere_radius: [1]}\n", "marbles.sphere_radius", "expected a number");
  expectError("fusion: {drop_misses: 1.5}\n", "fusion.drop_misses", "expected an integer");
  expectError("map: {origin: here}\n", "map.origin", "expected a list of 2 numbers");
  expectError("map: {width: 0}\n", "map", "width");
  expectError("map: {resolution: 0}\n", "map", "resolution");
  expectError("map: {height: 0}\n", "map", "width");
  expectError("map: {width: 10000, height: 5001}\n", "map", "5e7");
}

// The stated bounds are inclusive: a map of one cell, or of exactly 5e7, and one expected
// beam load.
TEST_F(PipelineConfigFile, ValuesOnTheirBoundsLoad) {
  EXPECT_EQ(loadPipelineConfig(write("map: {width: 1, height: 1}\n")).map.width, 1);
  EXPECT_EQ(loadPipelineConfig(write("map: {width: 10000, height: 5000}\n")).map.height, 5000);
  EXPECT_EQ(loadPipelineConfig(write("expected_beams: 1\n")).expected_beams, 1);
}

TEST_F(PipelineConfigFile, UnreadableOrNotYaml) {
  const std::string missing = (dir_ / "none.yaml").string();
  try {
    loadPipelineConfig(missing);
    ADD_FAILURE() << "no error for a missing file";
  } catch (const InputError& e) {
    marblebot::testing::expectInputError(e, missing, "", "does not exist");
  }
  expectError("lines: [unclosed\n", "yaml", "parse error");
}

// A good sweep of the default lidar: a wall 4 m ahead.
Scan goodScan() { return testing::makeScan({{{{4.0, -10}, {4.0, 10}}}, {}}, Pose2D{}); }

std::string scanKind(const Scan& scan, const PipelineConfig& config = {}) {
  const auto problem = checkScan(scan, config);
  return problem ? problem->kind : "ok";
}

TEST(CheckScan, EachDefectIsItsOwnKind) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(scanKind(goodScan()), "ok");
  Scan s = goodScan();
  s.ranges.clear();
  EXPECT_EQ(scanKind(s), "empty");
  s = goodScan();
  s.ranges.resize(150);
  EXPECT_EQ(scanKind(s), "beam_count");
  PipelineConfig other;
  other.expected_beams = 150;
  EXPECT_EQ(scanKind(s, other), "ok");
  s = goodScan();
  s.angle_increment = 0.0;
  EXPECT_EQ(scanKind(s), "angles");
  s = goodScan();
  s.angle_min = nan;
  EXPECT_EQ(scanKind(s), "angles");
  s = goodScan();
  s.range_min = 10.0;
  s.range_max = 1.0;
  EXPECT_EQ(scanKind(s), "range_limits");
  s = goodScan();
  s.range_min = -0.1;
  EXPECT_EQ(scanKind(s), "range_limits");
  s = goodScan();
  s.range_max = inf;
  EXPECT_EQ(scanKind(s), "range_limits");
  s = goodScan();
  s.mount_height = nan;
  EXPECT_EQ(scanKind(s), "mount");
  s = goodScan();
  s.mount_height = -0.4;
  EXPECT_EQ(scanKind(s), "mount");
  s = goodScan();
  s.mount = Vec2(nan, 0.0);
  EXPECT_EQ(scanKind(s), "mount");
  s = goodScan();
  for (float& r : s.ranges) r = nan;
  EXPECT_EQ(scanKind(s), "no_reading");
  for (float& r : s.ranges) r = -inf;
  EXPECT_EQ(scanKind(s), "no_reading");
}

TEST(CheckScan, OpenViewAndSomeNanAreUsable) {
  Scan s = goodScan();
  for (float& r : s.ranges) r = std::numeric_limits<float>::infinity();  // REP 117: no return
  EXPECT_EQ(scanKind(s), "ok");
  s = goodScan();
  for (std::size_t i = 0; i < s.ranges.size(); i += 2) s.ranges[i] = std::nanf("");
  EXPECT_EQ(scanKind(s), "ok");
}

TEST(CheckScan, TheReasonNamesTheField) {
  Scan s = goodScan();
  s.ranges.resize(150);
  const auto problem = checkScan(s, PipelineConfig{});
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->why, "ranges: 150 beams, expected 200");
}

struct Frame {
  CameraFrame frame;
  std::vector<std::uint8_t> data;
  int format = 1;
  Frame() : data(3 * 320 * 240, 0) {
    frame.width = 320;
    frame.height = 240;
    frame.row_stride = 3 * 320;
    frame.fx = frame.fy = 277.0;
    frame.cx = 160;
    frame.cy = 120;
    frame.rgb = data.data();
  }
  std::string kind() const {
    const auto problem = checkFrame(frame, format, data.size(), PipelineConfig{});
    return problem ? problem->kind : "ok";
  }
};

TEST(CheckFrame, EachDefectIsItsOwnKind) {
  EXPECT_EQ(Frame().kind(), "ok");
  Frame f;
  f.format = 2;
  EXPECT_EQ(f.kind(), "pixel_format");
  f = Frame();
  f.frame.width = 300;
  f.frame.row_stride = 900;
  EXPECT_EQ(f.kind(), "size");
  f = Frame();
  f.frame.height = 200;
  EXPECT_EQ(f.kind(), "size");
  f = Frame();
  f.frame.row_stride = 3 * 320 - 1;
  EXPECT_EQ(f.kind(), "row_stride");
  f = Frame();
  f.data.resize(f.data.size() - 1);
  EXPECT_EQ(f.kind(), "data");
  f = Frame();
  f.frame.row_stride = 3 * 320 + 4;  // padded rows need more data
  EXPECT_EQ(f.kind(), "data");
  f = Frame();
  f.frame.fx = 0.0;
  EXPECT_EQ(f.kind(), "intrinsics");
  f = Frame();
  f.frame.fy = std::numeric_limits<double>::infinity();
  EXPECT_EQ(f.kind(), "intrinsics");
  f = Frame();
  f.frame.cy = std::nan("");
  EXPECT_EQ(f.kind(), "intrinsics");
  f = Frame();
  f.frame.mount_height = std::nan("");
  EXPECT_EQ(f.kind(), "mount");
}

// A sphere of radius 0.5 cut by a beam plane 0.9 m up shows a 0.3 m circle: found only
// when the pipeline takes the sweep's height (with 0.4 m it expects 0.49 m circles).
TEST(Pipeline, UsesTheSweepsMountHeight) {
  const double height = 0.9;
  const double section = std::sqrt(0.25 - (height - 0.5) * (height - 0.5));
  Scan scan = testing::makeScan({{}, {{Vec2(2.5, 0.0), section}}}, Pose2D{});
  scan.mount_height = height;
  Pipeline pipeline;
  const ScanResult high = pipeline.processScan(0, scan, Pose2D{});
  ASSERT_EQ(high.marbles.size(), 1u);
  EXPECT_NEAR(high.marbles[0].world.x(), 2.5, 0.03);
  EXPECT_NEAR(high.marbles[0].sphere_radius, 0.5, 0.05);
  scan.mount_height = 0.4;
  EXPECT_TRUE(Pipeline().processScan(0, scan, Pose2D{}).marbles.empty());
}

// The building's axes come from the sweep's own wall lines, in the robot frame: a room
// turned 0.3 rad in the world, seen from a robot heading 1.0 rad, has its axes at -0.7 rad
// (modulo a quarter turn); a marble in the open gives none.
TEST(Pipeline, TheBuildingsAxesComeFromTheSweepsWalls) {
  const double turn = 0.3;
  auto at = [&](double x, double y) {
    return Vec2(x * std::cos(turn) - y * std::sin(turn), x * std::sin(turn) + y * std::cos(turn));
  };
  const Vec2 a = at(-4, -3), b = at(4, -3), c = at(4, 3), d = at(-4, 3);
  const Pose2D pose{0.5, 0.2, 1.0};
  const Scan room = testing::makeScan({{{a, b}, {b, c}, {c, d}, {d, a}}, {}}, pose, 0.01);
  const ScanResult result = Pipeline().processScan(0, room, pose);
  ASSERT_TRUE(result.building_axis);
  const double angle = std::atan2(result.building_axis->y(), result.building_axis->x());
  EXPECT_LT(std::abs(std::remainder(angle - (turn - pose.theta), M_PI / 2)), 0.01);
  const double section = std::sqrt(0.25 - 0.01);
  const Scan open = testing::makeScan({{}, {{Vec2(2.5, 0.0), section}}}, Pose2D{});
  EXPECT_FALSE(Pipeline().processScan(0, open, Pose2D{}).building_axis);
}

// The pipeline hands the sweep's axes to the lidar marble tests: far 1 m blocks beside walls
// that run along the same axes give a fraction of the marbles that the same pipeline gives
// with the aligned corner tests off (the other corner tests off in both).
TEST(Pipeline, TheLidarMarbleTestsUseTheSweepsAxes) {
  PipelineConfig on;
  on.lidar.short_face_points = 0;
  on.lidar.faces_context = 0;
  on.lidar.wall_run_points = 1000;
  on.lidar.right_corner_chi2 = -std::numeric_limits<double>::infinity();
  PipelineConfig off = on;
  off.lidar.aligned_corner_chi2 = off.lidar.aligned_short_chi2 = off.lidar.aligned_edge_chi2 =
      -std::numeric_limits<double>::infinity();
  off.lidar.aligned_faces_context = 0;
  auto detections = [](const PipelineConfig& config) {
    int n = 0;
    for (double d : {6.0, 7.0, 8.0, 9.0})
      for (double off_diagonal : {0.0, 0.3, 0.6}) {
        const double bearing = off_diagonal - M_PI / 4;
        const Vec2 near = d * Vec2(std::cos(bearing), std::sin(bearing));
        const Vec2 a = near, b = near + Vec2(1, 0), c = near + Vec2(1, 1), e = near + Vec2(0, 1);
        // Walls along x and y behind the sensor and to its left, clear of the block's view.
        const Vec2 p(-3, -9), q(-3, 4), r(9, 4);
        const testing::SyntheticWorld world{{{a, b}, {b, c}, {c, e}, {e, a}, {p, q}, {q, r}}, {}};
        for (unsigned seed = 1; seed <= 10; ++seed) {
          Pipeline pipeline(config);
          n += static_cast<int>(
              pipeline.processScan(0, testing::makeScan(world, Pose2D{}, 0.03, seed), Pose2D{})
                  .marbles.size());
        }
      }
    return n;
  };
  const int with_axes = detections(on), without = detections(off);
  EXPECT_GE(without, 6) << "in 120 sweeps: the far blocks should test the corner models";
  EXPECT_LE(with_axes, without / 2) << "in 120 sweeps, " << without << " without the axes";
}

// A marble's beams are left out of the map (a marble is no wall): no cell on or around it
// is marked occupied, while the wall beside its shadow is.
TEST(Pipeline, AMarblesBeamsAreLeftOutOfTheMap) {
  const double section = std::sqrt(0.25 - 0.01);  // a 0.5 m marble cut 0.4 m up
  const Scan scan =
      testing::makeScan({{{{5.0, -10.0}, {5.0, 10.0}}}, {{Vec2(2.5, 0.0), section}}}, Pose2D{});
  Pipeline pipeline;
  const ScanResult result = pipeline.processScan(0, scan, Pose2D{});
  ASSERT_EQ(result.marbles.size(), 1u);
  const OccupancyMap& map = pipeline.map();
  int on_marble = 0, wall = 0;
  for (int r = 0; r < map.height(); ++r) {
    for (int c = 0; c < map.width(); ++c) {
      const Vec2 at = map.config().origin + (Vec2(c, r) + Vec2(0.5, 0.5)) * map.config().resolution;
      const bool occupied = map.known(c, r) && map.logOdds(c, r) > 0.0;
      if ((at - Vec2(2.5, 0.0)).norm() < section + 0.15) on_marble += occupied;
      // The wall either side of the marble's shadow (|y| < 1).
      if (std::abs(at.x() - 5.0) < 0.1 && std::abs(at.y()) > 1.2 && std::abs(at.y()) < 4.0)
        wall += occupied;
    }
  }
  EXPECT_EQ(on_marble, 0);
  EXPECT_GT(wall, 10);
}

// What a frame could see is the narrower half of its width either side of the principal
// point, the edge pixel's outer half included (the image spans -0.5 .. width - 0.5 px). A
// lidar track is placed, as seen from the camera 3 m away, with its edge half a pixel
// inside that half or half a pixel outside it: inside, two black frames refute it; outside,
// it stays a candidate. With the principal point left and right of centre (the narrower
// half the left, then the right one).
TEST(Pipeline, AFrameSeesTheNarrowerHalfOfItsWidth) {
  const Vec2 marble(3.0, 0.0);
  const double section = std::sqrt(0.25 - 0.01);
  for (const double cx : {100.0, 220.0}) {
    for (const double past_edge : {-0.5, 0.5}) {  // px beyond the narrower half's edge
      Pipeline pipeline;
      const Scan scan = testing::makeScan({{}, {{marble, section}}}, Pose2D{});
      pipeline.processScan(0, scan, Pose2D{});
      pipeline.processScan(1, scan, Pose2D{});
      ASSERT_EQ(pipeline.fusion().tracks().size(), 1u);
      const MarbleTrack track = pipeline.fusion().tracks()[0];
      Frame f;
      f.frame.cx = cx;
      const double narrow = std::min(cx + 0.5, f.frame.width - 0.5 - cx);  // px
      const double d = 3.0;
      const double bearing =
          std::atan2(narrow + past_edge, f.frame.fx) - std::asin(track.radius / d);
      // The robot, heading east, where its camera sees the track so.
      const Pose2D robot{track.position.x() - f.frame.mount_x - d * std::cos(bearing),
                         track.position.y() - d * std::sin(bearing), 0.0};
      pipeline.processFrame(2, f.frame, robot);
      pipeline.processFrame(3, f.frame, robot);
      const MarbleTrack after = pipeline.fusion().tracks().at(0);
      SCOPED_TRACE(::testing::Message() << "cx " << cx << ", narrower half " << narrow
                                        << " px, the edge " << past_edge << " px past it");
      EXPECT_EQ(after.camera_misses, past_edge < 0 ? 2 : 0);
      EXPECT_EQ(after.refuted, past_edge < 0);
    }
  }
}
}  // namespace
}  // namespace marblebot::perception
