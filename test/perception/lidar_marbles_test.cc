// Lidar marbles on hand-made sweeps: free-standing marbles, a marble against a wall,
// room corners and convex corners (which must give nothing), flat walls, noise.
#include "perception/lidar_marbles.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "perception/corner_fit.h"
#include "synthetic.h"

namespace marblebot::perception {
namespace {

using testing::Disc;
using testing::makeScan;
using testing::SyntheticWorld;
using testing::Wall;

constexpr double kSection = 0.48990;  // sqrt(0.5² − 0.1²)

std::vector<LidarMarble> detect(const SyntheticWorld& world, const Pose2D& pose, double sigma = 0.0,
                                unsigned seed = 1) {
  const Scan scan = makeScan(world, pose, sigma, seed);
  LidarMarbleConfig config;
  config.noise_sigma = std::max(sigma, 0.005);
  const auto segments = splitSegments(scanPoints(scan, pose), scan.angle_increment);
  return detectLidarMarbles(segments, scan.mount, pose, config);
}

TEST(LidarMarbles, SectionRadiusAtBeamHeight) {
  EXPECT_NEAR(LidarMarbleConfig{}.sectionRadius(), kSection, 1e-4);
}

TEST(LidarMarbles, FreeStandingMarblesAtSeveralRanges) {
  for (double d : {1.0, 2.5, 5.0, 7.5}) {
    const Vec2 centre(d, 0.3 * d);
    SyntheticWorld world{{}, {{centre, kSection}}};
    const Pose2D pose{0.0, 0.0, 0.0};
    const auto found = detect(world, pose);
    ASSERT_EQ(found.size(), 1u) << d;
    // Its beams are every beam that returned from it (what the map then leaves out).
    const Scan scan = makeScan(world, pose);
    int first = -1, last = -1;
    for (int b = 0; b < static_cast<int>(scan.ranges.size()); ++b) {
      if (!std::isfinite(scan.ranges[static_cast<std::size_t>(b)])) continue;
      if (first < 0) first = b;
      last = b;
    }
    EXPECT_EQ(found[0].first_beam, first) << d;
    EXPECT_EQ(found[0].last_beam, last) << d;
    EXPECT_LT((found[0].world - centre).norm(), 0.02) << d;
    EXPECT_NEAR(found[0].sphere_radius, 0.5, 0.05) << d;
    EXPECT_NEAR(found[0].range, centre.norm(), 0.02);
    EXPECT_NEAR(found[0].bearing, std::atan2(centre.y(), centre.x()), 0.01);
  }
}

// A marble seen by exactly min_points beams (5) as a segment of its own, as far marbles
// in the open are: that one window is judged, and passes.
TEST(LidarMarbles, AMarbleOfExactlyMinPointsIsFound) {
  int cases = 0;
  for (double d = 8.0; d < 9.6; d += 0.05) {
    const Vec2 centre(d, 0.1 * d);
    SyntheticWorld world{{}, {{centre, kSection}}};
    const Scan scan = makeScan(world, Pose2D{});
    const auto segments = splitSegments(scanPoints(scan, Pose2D{}), scan.angle_increment);
    if (segments.size() != 1 || segments[0].size() != 5) continue;
    ++cases;
    const auto found = detect(world, Pose2D{});
    ASSERT_EQ(found.size(), 1u) << d;
    EXPECT_LT((found[0].world - centre).norm(), 0.05) << d;
  }
  EXPECT_GE(cases, 3);
}

// Test 3 on the fixed-radius circle: its centre must lie at least ρ/2 beyond the nearest
// arc point. Points on the flank of a marble only (62°..80° from the point facing the
// sensor, the silhouette at 81°) have their nearest point 0.42ρ in front of the centre:
// they pass the algebraic fit's looser ρ/4 screen and fail here, before the span test. The
// sensor is the lidar's mount, 0.2 m ahead of the robot centre (distances from it, not from
// the robot's origin).
TEST(LidarMarbles, AFlankOnlyArcFailsTheCurvatureTest) {
  const Vec2 sensor(0.2, 0.0), centre = sensor + Vec2(3.0, 0.0);
  std::vector<Vec2> points;
  for (int k = 0; k < 6; ++k) {
    const double from_front = (62.0 + 18.0 * k / 5.0) * std::numbers::pi / 180.0;
    const double a = std::numbers::pi - from_front;
    points.push_back(centre + kSection * Vec2(std::cos(a), std::sin(a)));
  }
  EXPECT_EQ(explainArc(points, sensor, LidarMarbleConfig{}), "curves away");
}

// Test 4, a circle must explain the points significantly better than a line: a short arc
// (±0.45 rad of the section circle, 8 points, 3 m ahead) whose points sit alternately 2 cm
// outside and inside it, judged at σ = 3 cm. The circle's SSE is 3.4 σ² (RMS 1.95 cm), the
// line's 6.1 σ² (2.62 cm): the line is worse by 2.7 σ², under line_chi2 (5), so no marble.
TEST(LidarMarbles, AShallowNoisyArcThatALineFitsNearlyAsWellIsNoMarble) {
  const Vec2 sensor(0.2, 0.0), centre = sensor + Vec2(3.0, 0.0);
  LidarMarbleConfig config;
  config.noise_sigma = 0.03;
  std::vector<Vec2> points;
  for (int k = 0; k < 8; ++k) {
    const double a = std::numbers::pi + 0.45 * (k - 3.5) / 3.5;
    const double r = kSection + (k % 2 == 0 ? 0.02 : -0.02);
    points.push_back(centre + r * Vec2(std::cos(a), std::sin(a)));
  }
  EXPECT_EQ(explainArc(points, sensor, config).rfind("line fits nearly as well", 0), 0u)
      << explainArc(points, sensor, config);
}

TEST(LidarMarbles, WorldFrameFromPose) {
  const Pose2D pose{3.0, -2.0, 1.0};
  const Vec2 centre = toParent(pose, Vec2(3.0, -1.0));
  SyntheticWorld world{{}, {{centre, kSection}}};
  const auto found = detect(world, pose);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_LT((found[0].world - centre).norm(), 0.02);
}

TEST(LidarMarbles, MarbleTouchingAWallIsFound) {
  // The marble's section touches the wall x = 4; seen from several angles.
  const Vec2 centre(4.0 - kSection, 0.0);
  SyntheticWorld world{{{{4, -10}, {4, 10}}}, {{centre, kSection}}};
  for (double y : {-2.0, 0.0, 1.5, 3.0}) {
    const auto found = detect(world, Pose2D{0.0, y, 0.0});
    ASSERT_EQ(found.size(), 1u) << y;
    EXPECT_LT((found[0].world - centre).norm(), 0.03) << y;
  }
}

TEST(LidarMarbles, MarbleInACorner) {
  const Vec2 centre(4.0 - kSection, 4.0 - kSection);
  SyntheticWorld world{{{{4, -10}, {4, 4}}, {{-10, 4}, {4, 4}}}, {{centre, kSection}}};
  const auto found = detect(world, Pose2D{0.0, 0.0, 0.7});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_LT((found[0].world - centre).norm(), 0.03);
}

TEST(LidarMarbles, NoDetectionInRoomCorners) {
  // A room seen from many poses: its concave corners curve away from the robot.
  SyntheticWorld room{
      {{{-3, -3}, {3, -3}}, {{3, -3}, {3, 3}}, {{3, 3}, {-3, 3}}, {{-3, 3}, {-3, -3}}}, {}};
  for (double x : {-2.0, 0.0, 1.5})
    for (double th : {0.0, 0.8, 2.4, -2.0})
      for (double sigma : {0.0, 0.01, 0.03}) {
        const auto found = detect(room, Pose2D{x, 0.5 * x, th}, sigma, 11);
        EXPECT_TRUE(found.empty()) << x << " " << th << " " << sigma;
      }
}

TEST(LidarMarbles, NoDetectionOnConvexCorners) {
  // A square pillar and a door jamb (wall ends): corners that bulge towards the robot.
  SyntheticWorld world{{{{2, -0.4}, {2.8, -0.4}},
                        {{2.8, -0.4}, {2.8, 0.4}},
                        {{2.8, 0.4}, {2, 0.4}},
                        {{2, 0.4}, {2, -0.4}},
                        {{-1, 3}, {1, 3}},
                        {{1, 3}, {1, 3.15}},
                        {{1, 3.15}, {-1, 3.15}}},
                       {}};
  for (double y : {-2.0, -1.0, 0.0, 1.0, 2.0})
    for (double sigma : {0.0, 0.01, 0.03}) {
      const auto found = detect(world, Pose2D{0.0, y, 0.2 * y}, sigma, 5);
      EXPECT_TRUE(found.empty()) << y << " " << sigma;
    }
}

TEST(LidarMarbles, NoDetectionOnFlatWalls) {
  SyntheticWorld world{{{{3, -10}, {3, 10}}, {{-10, 2}, {10, 2}}}, {}};
  for (double sigma : {0.0, 0.03}) EXPECT_TRUE(detect(world, Pose2D{}, sigma, 2).empty());
}

TEST(LidarMarbles, NoisyMarblesStillFound) {
  const Vec2 a(3.0, 1.0), b(4.0, -1.5);
  SyntheticWorld world{{{{6, -10}, {6, 10}}}, {{a, kSection}, {b, kSection}}};
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const auto found = detect(world, Pose2D{}, 0.01, seed);
    ASSERT_EQ(found.size(), 2u) << seed;
    for (const auto& m : found) {
      EXPECT_LT(std::min((m.world - a).norm(), (m.world - b).norm()), 0.05) << seed;
    }
  }
}

// At σ = 0.03 a marble 6–8 m away gives five to eight beams: the model tests weigh what
// so few points can tell (sums of squares in σ²), where fixed ratios of RMS missed most.
TEST(LidarMarbles, FarMarblesAtHighNoiseAreMostlyFound) {
  int found = 0, tries = 0;
  for (double d : {6.0, 7.0, 8.0})
    for (unsigned seed = 1; seed <= 10; ++seed) {
      const Vec2 centre(d, 0.2 * d);
      SyntheticWorld world{{}, {{centre, kSection}}};
      const auto marbles = detect(world, Pose2D{}, 0.03, seed);
      ++tries;
      found += marbles.size() == 1 && (marbles[0].world - centre).norm() < 0.15;
    }
  EXPECT_GE(found, 27) << "of " << tries;
}

// A 1 m block seen across its corner from far away at σ = 0.03: five to eight points on
// two faces fit a 0.49 m circle within the noise; the faces going on past the window tell
// it from a marble, whose flanking beams leave it.
TEST(LidarMarbles, AFarBlockCornerAtHighNoiseIsNoMarble) {
  const double h = 0.5 * std::sqrt(2.0);  // the block's half diagonal
  for (double d : {5.0, 6.5, 8.0}) {
    // A square of side 1 m turned 45°, its nearest corner towards the sensor.
    const Vec2 c(d, 0.0), n(c.x() - h, 0), s(c.x(), -h), f(c.x() + h, 0), w(c.x(), h);
    SyntheticWorld world{{{n, s}, {s, f}, {f, w}, {w, n}}, {}};
    for (unsigned seed = 1; seed <= 10; ++seed)
      EXPECT_TRUE(detect(world, Pose2D{}, 0.03, seed).empty()) << d << " seed " << seed;
  }
}

// The same block, axis-aligned and seen from 6–9.8 m at up to 43° off its diagonal (most of
// the far corner detections left on the tuning seeds): one face shows three to five points,
// the other one to three. Where only a point or two lie beyond the window, they and the
// window's end points make a short face that cuts the circle (short_face_points).
int farBlockDetections(const LidarMarbleConfig& base, double side = 1.0) {
  int detections = 0;
  for (double d : {6.0, 7.0, 8.0, 9.0, 9.8})
    for (double off : {0.0, 0.15, 0.3, 0.45, 0.6, 0.75}) {
      // The block's corner nearest the sensor, at range d in the direction that sees the
      // block at `off` rad from its diagonal.
      const double bearing = off - M_PI / 4;
      const Vec2 near = d * Vec2(std::cos(bearing), std::sin(bearing));
      const Vec2 a = near, b = near + Vec2(side, 0), c = near + Vec2(side, side),
                 e = near + Vec2(0, side);
      SyntheticWorld world{{{a, b}, {b, c}, {c, e}, {e, a}}, {}};
      for (unsigned seed = 1; seed <= 20; ++seed) {
        const Scan scan = makeScan(world, Pose2D{}, 0.03, seed);
        const auto segments = splitSegments(scanPoints(scan, Pose2D{}), scan.angle_increment);
        LidarMarbleConfig config = base;
        config.noise_sigma = 0.03;
        detections += static_cast<int>(
            detectLidarMarbles(segments, scan.mount, Pose2D{}, config, noReturnAngles(scan))
                .size());
      }
    }
  return detections;
}

// Every test of a window's context off (short faces, faces beyond the window, free and
// aligned, a wall running into it): the window's own model tests judge alone.
LidarMarbleConfig contextTestsOff() {
  LidarMarbleConfig config;
  config.short_face_points = 0;
  config.faces_context = 0;
  config.aligned_faces_context = 0;
  config.wall_run_points = 1000;
  return config;
}

TEST(LidarMarbles, AFarBlockSeenOffItsDiagonalIsRarelyAMarble) {
  // Without the short-face test: 17 of 600.
  EXPECT_LE(farBlockDetections(LidarMarbleConfig{}), 2) << "of 600 sweeps";
}

// The right-angled corner model alone (every other test of a corner's context off) takes
// most of those far block corners: the window's own points fit two perpendicular faces
// within the noise, an arc's do not.
TEST(LidarMarbles, ARightAngledCornerFitsAFarBlocksPointsBetterThanACircle) {
  const LidarMarbleConfig context_off = contextTestsOff();
  LidarMarbleConfig without = context_off;
  without.right_corner_chi2 = -std::numeric_limits<double>::infinity();
  const int with_test = farBlockDetections(context_off);
  const int without_test = farBlockDetections(without);
  EXPECT_GE(without_test, 20) << "of 600 sweeps: the far blocks should test the corner model";
  EXPECT_LE(with_test, without_test / 2) << "of 600 sweeps, " << without_test << " without it";
}

// The corner with its faces along the building's axes (test 5c), every test of a corner's
// context and the free right-angled corner off: known directions leave the corner model as
// many parameters as the circle, and the far block's own points fit it.
TEST(LidarMarbles, ACornerAlongTheBuildingsAxesFitsAFarBlocksPointsBetterThanACircle) {
  LidarMarbleConfig without = contextTestsOff();
  without.right_corner_chi2 = -std::numeric_limits<double>::infinity();
  LidarMarbleConfig with = without;
  with.building_axis = Vec2(1.0, 0.0);  // the far blocks' faces run along x and y
  const int with_test = farBlockDetections(with);
  const int without_test = farBlockDetections(without);
  EXPECT_GE(without_test, 40) << "of 600 sweeps: the far blocks should test the corner model";
  EXPECT_LE(with_test, without_test / 3) << "of 600 sweeps, " << without_test << " without it";
}

// A window of at most `aligned_short_points` points meets `aligned_short_chi2`, a longer one
// `aligned_corner_chi2`: with the short bound out of reach, a marble seen by 5 or 6 beams
// 6–9.6 m away is lost and one 3 m away (over 6 beams) is still found; with no window short, all
// are found.
TEST(LidarMarbles, AShortWindowMeetsTheShortBound) {
  LidarMarbleConfig config;
  config.building_axis = Vec2(1.0, 0.0);
  config.aligned_short_chi2 = 1e9;
  LidarMarbleConfig no_short = config;
  no_short.aligned_short_points = 0;
  auto detections = [](const Scan& scan, const LidarMarbleConfig& c) {
    return detectLidarMarbles(splitSegments(scanPoints(scan, Pose2D{}), scan.angle_increment),
                              scan.mount, Pose2D{}, c);
  };
  int cases[2] = {0, 0};               // 5 and 6 beams
  for (double bearing : {0.1, 0.111})  // on a beam, and half-way between two beams
    for (double d = 6.0; d < 9.6; d += 0.05) {
      const Vec2 centre = d * Vec2(std::cos(bearing), std::sin(bearing));
      const Scan scan = makeScan(SyntheticWorld{{}, {{centre, kSection}}}, Pose2D{});
      const auto segments = splitSegments(scanPoints(scan, Pose2D{}), scan.angle_increment);
      if (segments.size() != 1 || segments[0].size() < 5 || segments[0].size() > 6) continue;
      ++cases[segments[0].size() - 5];
      EXPECT_TRUE(detections(scan, config).empty()) << d;
      const auto found = detections(scan, no_short);
      ASSERT_EQ(found.size(), 1u) << d;
      EXPECT_LT((found[0].world - centre).norm(), 0.05) << d;
    }
  EXPECT_GE(cases[0], 3);
  EXPECT_GE(cases[1], 3);
  const Vec2 near(3.0, 0.3);
  const auto found = detections(makeScan(SyntheticWorld{{}, {{near, kSection}}}, Pose2D{}), config);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_GT(found[0].npoints, config.aligned_short_points);
  EXPECT_LT((found[0].world - near).norm(), 0.05);
}

// On far block corners, where windows hold 5–8 points, the short bound takes a part of what
// the general bound lets through (the window's own tests alone).
TEST(LidarMarbles, TheShortBoundTakesFarBlockCornersTheGeneralBoundPasses) {
  LidarMarbleConfig with = contextTestsOff();
  with.right_corner_chi2 = -std::numeric_limits<double>::infinity();
  with.building_axis = Vec2(1.0, 0.0);
  LidarMarbleConfig without = with;
  without.aligned_short_points = 0;
  const int with_bound = farBlockDetections(with);
  const int without_bound = farBlockDetections(without);
  EXPECT_LE(with_bound, without_bound - 4) << "of 600 sweeps";
  std::cerr << "far block corners passing: " << with_bound << " with the short bound, "
            << without_bound << " without\n";
}

// The aligned corner with the window's context (test 6c) alone, the window's own corner
// tests off: a 3 m block's faces go on past the window along the axes.
TEST(LidarMarbles, AlignedFacesBeyondTheWindowRejectAFarBlock) {
  LidarMarbleConfig with = contextTestsOff();
  with.aligned_faces_context = LidarMarbleConfig{}.aligned_faces_context;
  with.right_corner_chi2 = with.aligned_corner_chi2 = with.aligned_short_chi2 =
      with.aligned_edge_chi2 = -std::numeric_limits<double>::infinity();
  with.building_axis = Vec2(1.0, 0.0);
  LidarMarbleConfig without = with;
  without.aligned_faces_context = 0;
  const int with_test = farBlockDetections(with, 3.0);
  const int without_test = farBlockDetections(without, 3.0);
  EXPECT_GE(without_test, 40) << "of 600 sweeps";
  EXPECT_LE(with_test, without_test / 3) << "of 600 sweeps, " << without_test << " without it";
}

// The aligned tests cost far marbles little, whatever the axes' direction to the view.
TEST(LidarMarbles, FarMarblesAtHighNoiseAreMostlyFoundWithTheAxesKnown) {
  for (double axis : {0.0, 0.4, M_PI / 4}) {
    int found = 0, tries = 0;
    for (double d : {6.0, 7.0, 8.0})
      for (unsigned seed = 1; seed <= 10; ++seed) {
        const Vec2 centre(d, 0.2 * d);
        const Scan scan = makeScan(SyntheticWorld{{}, {{centre, kSection}}}, Pose2D{}, 0.03, seed);
        LidarMarbleConfig config;
        config.noise_sigma = 0.03;
        config.building_axis = Vec2(std::cos(axis), std::sin(axis));
        const auto segments = splitSegments(scanPoints(scan, Pose2D{}), scan.angle_increment);
        const auto marbles = detectLidarMarbles(segments, scan.mount, Pose2D{}, config);
        ++tries;
        found += marbles.size() == 1 && (marbles[0].world - centre).norm() < 0.15;
      }
    EXPECT_GE(found, 27) << "of " << tries << ", axis " << axis;
  }
}

// A window at the sweep's first or last beam meets `aligned_edge_chi2`, one inside it
// `aligned_corner_chi2`: with the edge's bound out of reach, a marble cut by either edge is
// found only on the beams short of it. Without the sweep's beam count no end is the edge.
TEST(LidarMarbles, AWindowAtTheSweepsEdgeMeetsTheEdgeBound) {
  for (double side : {-1.0, 1.0}) {
    const double bearing = side * (2.26889 - 0.1);  // the edge beam cuts the arc's rim
    const Vec2 centre = 3.0 * Vec2(std::cos(bearing), std::sin(bearing));
    const Scan scan = makeScan(SyntheticWorld{{}, {{centre, kSection}}}, Pose2D{});
    const auto segments = splitSegments(scanPoints(scan, Pose2D{}), scan.angle_increment);
    LidarMarbleConfig config;
    config.noise_sigma = 0.005;
    config.building_axis = Vec2(1.0, 0.0);
    config.sweep_beams = static_cast<int>(scan.ranges.size());
    const auto free = detectLidarMarbles(segments, scan.mount, Pose2D{}, config);
    ASSERT_EQ(free.size(), 1u) << side;
    const int edge_beam = side < 0 ? 0 : config.sweep_beams - 1;
    EXPECT_TRUE(free[0].first_beam == edge_beam || free[0].last_beam == edge_beam) << side;
    config.aligned_edge_chi2 = 1e9;
    const auto cut = detectLidarMarbles(segments, scan.mount, Pose2D{}, config);
    ASSERT_EQ(cut.size(), 1u) << side;
    EXPECT_NE(side < 0 ? cut[0].first_beam : cut[0].last_beam, edge_beam) << side;
    EXPECT_LT((cut[0].world - centre).norm(), 0.05) << side;
    config.sweep_beams = 0;
    const auto unknown = detectLidarMarbles(segments, scan.mount, Pose2D{}, config);
    ASSERT_EQ(unknown.size(), 1u) << side;
    EXPECT_TRUE(unknown[0].first_beam == edge_beam || unknown[0].last_beam == edge_beam) << side;
  }
}

// explainArc has no sweep to place the window in: it judges it as inside the sweep. An exact
// arc seen across the axes' diagonal, with σ set so that the aligned corner fits it 1 σ² worse
// than the circle, passes test 5c (bound −1) and would fail it at the edge's bound (+3).
TEST(LidarMarbles, ExplainArcJudgesAWindowAsInsideTheSweep) {
  const Scan scan = makeScan(SyntheticWorld{{}, {{Vec2(6.0, 0.0), kSection}}}, Pose2D{});
  std::vector<Vec2> arc;
  for (const ScanPoint& p : scanPoints(scan, Pose2D{})) arc.push_back(p.robot);
  LidarMarbleConfig config;
  config.building_axis = Vec2(std::cos(M_PI / 4), std::sin(M_PI / 4));
  config.noise_sigma = std::sqrt(alignedCornerSse(arc, *config.building_axis));
  EXPECT_EQ(explainArc(arc, scan.mount, config), "accepted") << config.noise_sigma;
  config.aligned_corner_chi2 = 1.5;
  EXPECT_EQ(explainArc(arc, scan.mount, config), "corner along the building's axes fits as well");
}

// The 45° block of AFarBlockCornerAtHighNoiseIsNoMarble, 4–7 m away and up to 0.3 rad off the
// sensor's axis, with the short-face test off: the faces test's quantile for context on both sides
// alone rejects its corner (with the one-sided quantile there, 6 of 400 sweeps give a marble).
TEST(LidarMarbles, ContextOnBothSidesOfABlockCornerRejectsIt) {
  const double h = 0.5 * std::sqrt(2.0);
  LidarMarbleConfig config;
  config.short_face_points = 0;
  config.noise_sigma = 0.03;
  int detections = 0;
  for (double d : {4.0, 5.0, 6.0, 7.0})
    for (double off : {-0.3, -0.15, 0.0, 0.15, 0.3}) {
      const Vec2 c = d * Vec2(std::cos(off), std::sin(off));
      const Vec2 n(c.x() - h, c.y()), s(c.x(), c.y() - h), f(c.x() + h, c.y()), w(c.x(), c.y() + h);
      SyntheticWorld world{{{n, s}, {s, f}, {f, w}, {w, n}}, {}};
      for (unsigned seed = 1; seed <= 20; ++seed) {
        const Scan scan = makeScan(world, Pose2D{}, 0.03, seed);
        const auto segments = splitSegments(scanPoints(scan, Pose2D{}), scan.angle_increment);
        detections += static_cast<int>(
            detectLidarMarbles(segments, scan.mount, Pose2D{}, config, noReturnAngles(scan))
                .size());
      }
    }
  EXPECT_LE(detections, 1) << "of 400 sweeps";
}

// A marble stops every beam that crosses it: a beam with no return through the middle of
// the arc's circle (a wall end seen against open space fitted by a circle) rejects it; an
// open beam beside the circle, or grazing its edge, does not.
// One marble in the open at (3, 0.5), exact ranges, judged at σ = 5 mm: the look-through
// tests' sweep.
struct LoneMarble {
  Vec2 centre{3.0, 0.5};
  Scan scan = makeScan(SyntheticWorld{{}, {{centre, kSection}}}, Pose2D{});
  std::vector<Segment> segments = splitSegments(scanPoints(scan, Pose2D{}), scan.angle_increment);
  LidarMarbleConfig config = [] {
    LidarMarbleConfig c;
    c.noise_sigma = 0.005;
    return c;
  }();
};

TEST(LidarMarbles, AnOpenBeamThroughTheCircleRejectsIt) {
  const LoneMarble lone;
  const auto& [centre, scan, segments, config] = lone;
  const Vec2 to_centre = centre - scan.mount;
  const double through = std::atan2(to_centre.y(), to_centre.x());
  const double edge = through + std::asin((kSection - 0.01) / to_centre.norm());
  EXPECT_EQ(detectLidarMarbles(segments, scan.mount, Pose2D{}, config).size(), 1u);
  const std::vector<double> beside{1.0, -0.5, edge};
  EXPECT_EQ(detectLidarMarbles(segments, scan.mount, Pose2D{}, config, beside).size(), 1u);
  const std::vector<double> across{1.0, through};
  EXPECT_TRUE(detectLidarMarbles(segments, scan.mount, Pose2D{}, config, across).empty());
}

// A beam that enters the circle and returns from inside it, behind the arc's front but in
// front of its far side, saw through it as surely as one that returns from beyond: the
// depth that counts is where the ray enters the circle. A lone return on the ray through
// the centre, as a segment of its own: 0.2 m past the entry rejects the arc; at the entry
// (on the circle's front, where the marble's own beam would return) it does not.
TEST(LidarMarbles, AReturnFromInsideTheCircleIsALookThrough) {
  const LoneMarble lone;
  const auto& [centre, scan, marble, config] = lone;
  ASSERT_EQ(detectLidarMarbles(marble, scan.mount, Pose2D{}, config).size(), 1u);
  const Vec2 to_centre = centre - scan.mount;
  const Vec2 ray = to_centre.normalized();
  const double entry = to_centre.norm() - kSection;
  for (const auto& [depth, found] : {std::pair{entry + 0.2, 0u}, std::pair{entry, 1u}}) {
    auto segments = marble;
    ScanPoint p;
    p.beam = 999;
    p.range = depth;
    p.angle = std::atan2(ray.y(), ray.x());
    p.robot = scan.mount + depth * ray;
    p.world = p.robot;
    segments.push_back({p});
    EXPECT_EQ(detectLidarMarbles(segments, scan.mount, Pose2D{}, config).size(), found)
        << "a return " << depth - entry << " m past the entry";
  }
}

// The corner detections on bigworld's tuning seeds: a 0.2 m thick wall ending at x = 1,
// a marble resting just beyond its end, seen from below so that the wall's face (y = 3) and
// the marble are one segment. A window of four face points and the marble's first point
// fits a 0.49 m circle within the noise; the wall's line, running on into that window,
// crosses the circle (its centre lies behind the face), so no marble can be there. The
// real marble, whose arc leaves the face's line at once, must still be found. Also with the
// corner-with-faces test off (faces_context 0), which rejects some of these windows too:
// the wall test alone must.
TEST(LidarMarbles, AWallFaceRunningIntoAnArcIsNoMarble) {
  const Vec2 marble(1.5, 3.4);
  SyntheticWorld world{{{{-10, 3}, {1, 3}}, {{1, 3}, {1, 3.2}}, {{1, 3.2}, {-10, 3.2}}},
                       {{marble, kSection}}};
  for (int faces : {LidarMarbleConfig{}.faces_context, 0})
    for (double y : {0.0, 0.5, 1.0})
      for (unsigned seed = 1; seed <= 3; ++seed) {
        const Pose2D pose{-1.0, y, 1.0};
        const Scan scan = makeScan(world, pose, 0.01, seed);
        LidarMarbleConfig config;
        config.noise_sigma = 0.01;
        config.faces_context = faces;
        const auto segments = splitSegments(scanPoints(scan, pose), scan.angle_increment);
        const auto found =
            detectLidarMarbles(segments, scan.mount, pose, config, noReturnAngles(scan));
        ASSERT_EQ(found.size(), 1u) << faces << " " << y << " " << seed;
        EXPECT_LT((found[0].world - marble).norm(), 0.05) << faces << " " << y << " " << seed;
      }
}

// A narrow board just beyond a marble's silhouette, level with it or behind it: one to
// three returns in the marble's segment beyond the arc (the beams are 1.3° apart: 5-10 cm
// at 2-4.4 m), mostly too few for a face of their own. With the arc's end points they do
// not lie on one line (the arc bends at its silhouette), so they are no short face, and the
// marble is found.
TEST(LidarMarbles, AFewReturnsOfANarrowBoardBesideTheArcAreNoFace) {
  for (double d : {2.0, 3.0, 4.0}) {
    for (double length : {0.05, 0.1, 0.15}) {
      for (double behind : {0.0, 0.2, 0.4}) {
        const Vec2 centre(d, 0.0);
        // Past the silhouette's bearing by 1 cm, on a line across the view.
        const double y0 = (d + behind) * std::tan(std::asin(kSection / d)) + 0.01;
        SyntheticWorld world{{{{d + behind, y0}, {d + behind, y0 + length}}}, {{centre, kSection}}};
        const auto found = detect(world, Pose2D{});
        ASSERT_EQ(found.size(), 1u) << d << " " << length << " " << behind;
        EXPECT_LT((found[0].world - centre).norm(), 0.03) << d << " " << length << " " << behind;
      }
    }
  }
}

TEST(LidarMarbles, TwoMarblesSideBySide) {
  const Vec2 a(3.0, kSection), b(3.0, -kSection);
  SyntheticWorld world{{}, {{a, kSection}, {b, kSection}}};
  const auto found = detect(world, Pose2D{});
  ASSERT_EQ(found.size(), 2u);
}

// Two touching marbles one behind the other's flank, 2–7 m away and turned about their
// contact: one segment where the first arc ends and the second begins, sharing a beam or
// two. The search goes on from the first arc's last beams, so the second is found however
// few beams it has beyond them.
TEST(LidarMarbles, TouchingMarblesInOneSegmentAreBothFound) {
  int pairs = 0, missed = 0;
  for (double d = 2.0; d <= 7.0; d += 0.5) {
    for (double turn = 0.0; turn < 1.2; turn += 0.3) {
      const Vec2 a(d, 0.0);
      const Vec2 b = a + 2.0 * kSection * Vec2(std::sin(turn), -std::cos(turn));
      SyntheticWorld world{{}, {{a, kSection}, {b, kSection}}};
      const Scan scan = makeScan(world, Pose2D{});
      const auto segments = splitSegments(scanPoints(scan, Pose2D{}), scan.angle_increment);
      if (segments.size() != 1) continue;  // a range jump at the contact: two segments
      // Only pairs that show each marble to enough beams (the hidden one's flank can be
      // too little for any detector).
      auto beams_on = [&](const Vec2& centre) {
        return std::count_if(segments[0].begin(), segments[0].end(), [&](const ScanPoint& p) {
          return std::abs((p.robot - centre).norm() - kSection) < 1e-6;
        });
      };
      if (beams_on(a) < 6 || beams_on(b) < 6) continue;
      ++pairs;
      LidarMarbleConfig config;
      config.noise_sigma = 0.005;
      const auto found = detectLidarMarbles(segments, scan.mount, Pose2D{}, config);
      if (found.size() != 2) ++missed;
    }
  }
  EXPECT_GE(pairs, 20);
  EXPECT_EQ(missed, 0) << "of " << pairs;
}

// A window that takes in a beam or two of a touching wall or marble is refitted on the
// marble's own points only: on exact ranges the centre and the free radius come out to
// the millimetre, where the foreign beams would pull them by centimetres.
TEST(LidarMarbles, TouchingNeighboursAreLeftOutOfTheFit) {
  struct Case {
    const char* what;
    SyntheticWorld world;
    std::vector<Vec2> centres;
    Pose2D pose;
  };
  const Vec2 wall_marble(4.0 - kSection, 0.0);
  const std::vector<Case> cases{
      {"against a wall",
       {{{{4, -10}, {4, 10}}}, {{wall_marble, kSection}}},
       {wall_marble},
       {0, 1.5, 0}},
      {"against a wall, other side",
       {{{{4, -10}, {4, 10}}}, {{wall_marble, kSection}}},
       {wall_marble},
       {0, -2.0, 0}},
      {"side by side",
       {{}, {{Vec2(3.0, kSection), kSection}, {Vec2(3.0, -kSection), kSection}}},
       {Vec2(3.0, kSection), Vec2(3.0, -kSection)},
       {}}};
  for (const Case& c : cases) {
    const auto found = detect(c.world, c.pose);
    ASSERT_EQ(found.size(), c.centres.size()) << c.what;
    for (const LidarMarble& m : found) {
      double error = 1e9;
      for (const Vec2& centre : c.centres) error = std::min(error, (m.world - centre).norm());
      EXPECT_LT(error, 0.002) << c.what;
      EXPECT_NEAR(m.section_radius, kSection, 0.002) << c.what;
    }
  }
}

}  // namespace
}  // namespace marblebot::perception
