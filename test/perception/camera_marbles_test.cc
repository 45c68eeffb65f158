// Camera marbles on hand-drawn frames: single, cut by each border, overlapping pairs,
// occluded by a wall, and frames with nothing blue.
#include "perception/camera_marbles.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <utility>

#include "synthetic.h"

namespace marblebot::perception {
namespace {

using testing::SyntheticImage;

// Camera-to-centre distance of a detection (the detector also reports it).
double distanceOf(const CameraMarble& m) { return m.distance; }

TEST(CameraMarbles, NothingBlueNothingFound) {
  SyntheticImage image;
  cv::rectangle(image.rgb, cv::Rect(50, 50, 100, 60), cv::Scalar(200, 30, 30), cv::FILLED);
  CameraMarbleDetector detector;
  EXPECT_TRUE(detector.detect(image.frame(), Pose2D{}).empty());
}

// A frame without pixels (no image, or a size of 0) has no marbles, and is no error.
TEST(CameraMarbles, AFrameWithoutPixelsHasNone) {
  SyntheticImage image;
  cv::circle(image.rgb, {160, 120}, 40, cv::Scalar(0, 0, 204), cv::FILLED);
  CameraMarbleDetector detector;
  ASSERT_FALSE(detector.detect(image.frame(), Pose2D{}).empty());
  for (const auto& [width, height] : {std::pair{0, 240}, std::pair{320, 0}, std::pair{0, 0}}) {
    CameraFrame frame = image.frame();
    frame.width = width;
    frame.height = height;
    EXPECT_TRUE(detector.detect(frame, Pose2D{}).empty()) << width << " × " << height;
  }
  CameraFrame none = image.frame();
  none.rgb = nullptr;
  EXPECT_TRUE(detector.detect(none, Pose2D{}).empty());
}

// The hue window must lie within 90..150 (where blue is the largest channel, the blue test's
// premise); a window of one hue is a window: the renderer's flat marble blue (0, 0, 204) is
// hue 120 exactly.
TEST(CameraMarbles, TheHueWindowIsCheckedAndMayBeOneHue) {
  for (const auto& [lo, hi] : {std::pair{89, 140}, {100, 151}, {130, 120}}) {
    CameraMarbleConfig c;
    c.hue_min = lo, c.hue_max = hi;
    EXPECT_THROW(CameraMarbleDetector{c}, std::invalid_argument) << lo << ".." << hi;
  }
  CameraMarbleConfig widest;
  widest.hue_min = 90, widest.hue_max = 150;
  EXPECT_NO_THROW(CameraMarbleDetector{widest});
  CameraMarbleConfig one;
  one.hue_min = one.hue_max = 120;
  CameraMarbleDetector detector(one);
  SyntheticImage image;
  image.drawMarble(3.0, 0.0);
  EXPECT_EQ(detector.detect(image.frame(), Pose2D{}).size(), 1u);
}

TEST(CameraMarbles, SingleMarbleRangeAndBearing) {
  for (double d : {1.5, 3.0, 6.0, 9.5}) {
    for (double bearing : {0.0, 0.3, -0.35}) {
      SyntheticImage image;
      image.drawMarble(d, bearing);
      CameraMarbleDetector detector;
      const auto found = detector.detect(image.frame(), Pose2D{});
      ASSERT_EQ(found.size(), 1u) << d << " " << bearing;
      EXPECT_NEAR(distanceOf(found[0]), d, 0.05 * d) << d << " " << bearing;
      EXPECT_NEAR(found[0].bearing, std::atan2(d * std::sin(bearing), 0.2 + d * std::cos(bearing)),
                  0.03)
          << d << " " << bearing;
    }
  }
}

TEST(CameraMarbles, WorldPositionFromPose) {
  SyntheticImage image;
  image.drawMarble(4.0, 0.0);
  const Pose2D pose{2.0, 1.0, 1.5707963};
  CameraMarbleDetector detector;
  const auto found = detector.detect(image.frame(), pose);
  ASSERT_EQ(found.size(), 1u);
  // 0.2 m mount + ~4 m ahead, i.e. north of the robot.
  const double horizontal = std::sqrt(16.0 - 0.15 * 0.15);
  EXPECT_NEAR(found[0].world.x(), 2.0, 0.08);
  EXPECT_NEAR(found[0].world.y(), 1.0 + 0.2 + horizontal, 0.2);
}

TEST(CameraMarbles, CutByTheImageBorder) {
  // Marbles whose centre is near or beyond the left/right border and a close marble that
  // runs off the bottom: the radius comes from the visible arc only.
  const double half_fov = 1.047 / 2;
  for (double bearing : {half_fov, -half_fov, half_fov + 0.05}) {
    SyntheticImage image;
    image.drawMarble(3.0, bearing);
    CameraMarbleDetector detector;
    const auto found = detector.detect(image.frame(), Pose2D{});
    ASSERT_EQ(found.size(), 1u) << bearing;
    EXPECT_TRUE(found[0].touches_border);
    EXPECT_NEAR(distanceOf(found[0]), 3.0, 0.08 * 3.0) << bearing;
  }
  SyntheticImage close;
  close.drawMarble(1.2, 0.0);  // runs off the top and the bottom of the image
  CameraMarbleDetector detector;
  const auto found = detector.detect(close.frame(), Pose2D{});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(distanceOf(found[0]), 1.2, 0.08 * 1.2);
}

// A marble cut by the bottom edge only (the picture moved 60 rows down, the principal
// point with it): the outline's pixels on the bottom row are the image's edge, not the
// marble's, so they are left out of the fit and the detection says it touches the border.
TEST(CameraMarbles, CutByTheBottomEdgeOnly) {
  SyntheticImage image;
  image.drawMarble(1.6, 0.0);  // rows 3 .. 185 of 240, centred on the principal point
  cv::Mat shifted(image.rgb.size(), image.rgb.type(), cv::Scalar(128, 128, 128));
  image.rgb(cv::Rect(0, 0, 320, 180)).copyTo(shifted(cv::Rect(0, 60, 320, 180)));
  image.rgb = shifted;
  CameraFrame frame = image.frame();
  frame.cy = 180.0;
  CameraMarbleDetector detector;
  const auto found = detector.detect(frame, Pose2D{});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_TRUE(found[0].touches_border);
  EXPECT_NEAR(distanceOf(found[0]), 1.6, 0.08 * 1.6);
  EXPECT_NEAR(found[0].bearing, 0.0, 0.02);
}

TEST(CameraMarbles, OverlappingPairIsSeparated) {
  // The far marble first, the near one drawn over it, overlapping by about a third.
  struct Pair {
    double far_d, far_b, near_d, near_b;
  };
  for (const Pair& p :
       {Pair{6.0, 0.05, 3.0, -0.05}, Pair{5.0, -0.1, 4.0, 0.0}, Pair{8.0, 0.2, 4.0, 0.1}}) {
    SyntheticImage image;
    image.drawMarble(p.far_d, p.far_b);
    image.drawMarble(p.near_d, p.near_b);
    CameraMarbleDetector detector;
    auto found = detector.detect(image.frame(), Pose2D{});
    ASSERT_EQ(found.size(), 2u) << p.far_d << " " << p.near_d;
    std::sort(found.begin(), found.end(),
              [](const auto& a, const auto& b) { return a.distance < b.distance; });
    EXPECT_NEAR(found[0].distance, p.near_d, 0.06 * p.near_d);
    EXPECT_NEAR(found[1].distance, p.far_d, 0.08 * p.far_d);
  }
}

// One blob yields at most max_per_blob marbles: an overlapping pair is one blob, so a
// limit of 1 keeps only the first cone found, and 2 finds both.
TEST(CameraMarbles, AtMostMaxPerBlobFromOneBlob) {
  SyntheticImage image;
  image.drawMarble(6.0, 0.05);
  image.drawMarble(3.0, -0.05);
  for (const int limit : {1, 2}) {
    CameraMarbleConfig config;
    config.max_per_blob = limit;
    CameraMarbleDetector detector(config);
    EXPECT_EQ(detector.detect(image.frame(), Pose2D{}).size(), static_cast<std::size_t>(limit))
        << "max_per_blob " << limit;
  }
}

TEST(CameraMarbles, OccludedByAWall) {
  // A grey wall edge hides the right third of the marble.
  SyntheticImage image;
  image.drawMarble(4.0, 0.0);
  const cv::Vec3d c = image.project(4.0, 0.0);
  cv::rectangle(image.rgb, cv::Point(int(c[0] + 0.4 * c[2]), 0), cv::Point(319, 239),
                cv::Scalar(90, 90, 90), cv::FILLED);
  CameraMarbleDetector detector;
  const auto found = detector.detect(image.frame(), Pose2D{});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].distance, 4.0, 0.08 * 4.0);
}

TEST(CameraMarbles, SplitByAPostIsOneMarble) {
  // A thin grey post in front of a marble cuts its disc into two blobs; each half's outer
  // arc fits the same sphere, which is one marble, not two (the duplicate test).
  for (double d : {1.5, 2.5}) {
    SyntheticImage image;
    image.drawMarble(d, 0.0);
    const cv::Vec3d c = image.project(d, 0.0);
    const int half_width = std::max(1, static_cast<int>(0.08 * c[2]));
    cv::rectangle(image.rgb, cv::Point(int(c[0]) - half_width, 0),
                  cv::Point(int(c[0]) + half_width, 239), cv::Scalar(90, 90, 90), cv::FILLED);
    CameraMarbleDetector detector;
    const auto found = detector.detect(image.frame(), Pose2D{});
    ASSERT_EQ(found.size(), 1u) << d;
    EXPECT_NEAR(found[0].distance, d, 0.08 * d) << d;
  }
}

TEST(CameraMarbles, ShadedMarble) {
  // A darker lower half, as a lit sphere would be, is still the same marble.
  SyntheticImage image;
  image.drawMarble(3.0, 0.1, {0, 0, 204});
  const cv::Vec3d c = image.project(3.0, 0.1);
  cv::Mat lower = image.rgb(cv::Rect(0, int(c[1]), 320, 240 - int(c[1])));
  cv::Mat mask;
  cv::inRange(lower, cv::Scalar(0, 0, 200), cv::Scalar(0, 0, 210), mask);
  lower.setTo(cv::Scalar(0, 0, 70), mask);
  CameraMarbleDetector detector;
  const auto found = detector.detect(image.frame(), Pose2D{});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].distance, 3.0, 0.05 * 3.0);
}

// The hypothesis triples along a contour of m points: a short visible arc (an eighth of the
// contour, anywhere on it) holds whole triples, some triples span most of the outline, and
// their number stays below 4 × 96 whatever m is (the cost of a blob).
TEST(CameraMarbles, ContourTriplesCoverShortArcsAndWholeOutlines) {
  std::vector<ContourTriple> triples;
  for (const std::size_t m : {20u, 48u, 60u, 97u, 200u, 433u, 700u}) {
    contourTriples(m, &triples);
    ASSERT_FALSE(triples.empty()) << m;
    EXPECT_LE(triples.size(), 4u * 96u) << m;  // starts: m / floor(m / 48) < 96
    auto ahead = [m](std::uint32_t from, std::uint32_t to) { return (to + m - from) % m; };
    std::size_t widest = 0;
    for (const auto& t : triples) {
      ASSERT_LT(std::max({t.a, t.b, t.c}), m);
      EXPECT_TRUE(t.a != t.b && t.b != t.c && t.a != t.c) << m;
      widest = std::max(widest, std::min({ahead(t.a, t.b), ahead(t.b, t.c), ahead(t.c, t.a)}));
    }
    EXPECT_GE(widest, m / 3) << m << ": no triple spread over the whole outline";
    if (m < 48) continue;  // fewer points than starts: every position starts triples
    const std::size_t arc = (m + 7) / 8;
    for (std::uint32_t w = 0; w < m; ++w) {
      const bool inside = std::any_of(triples.begin(), triples.end(), [&](const auto& t) {
        return ahead(w, t.a) < arc && ahead(w, t.b) < arc && ahead(w, t.c) < arc;
      });
      ASSERT_TRUE(inside) << "m " << m << ": no triple within positions " << w << " + " << arc;
    }
  }
}

// The hypothesis sampling along the contour (triples a gap and two gaps apart, at several
// gaps, from about 48 starts on the contour that remains after each cone): a marble of which
// a wall leaves only a segment of a third of the diameter is still measured right; the
// straight wall edge is a third of its contour.
TEST(CameraMarbles, MostlyHiddenByAWallKeepsItsCentreAndRadius) {
  for (const double visible : {0.35, 0.5}) {  // of the diameter, from the left
    SyntheticImage image;
    image.drawMarble(4.0, 0.05);
    const cv::Vec3d c = image.project(4.0, 0.05);
    const int edge = static_cast<int>(c[0] - c[2] + 2.0 * visible * c[2]);
    cv::rectangle(image.rgb, cv::Point(edge, 0), cv::Point(319, 239), cv::Scalar(90, 90, 90),
                  cv::FILLED);
    CameraMarbleDetector detector;
    const auto found = detector.detect(image.frame(), Pose2D{});
    ASSERT_EQ(found.size(), 1u) << visible;
    EXPECT_NEAR(found[0].distance, 4.0, 0.03 * 4.0) << visible;
    EXPECT_NEAR(found[0].u, c[0], 1.5) << visible;
    EXPECT_NEAR(found[0].v, c[1], 1.5) << visible;
    EXPECT_NEAR(found[0].radius_px, c[2], 1.0) << visible;
  }
}

// A marble beyond the side of the field of view, of which the image shows a sliver 5–8 px
// wide: off axis the outline is an ellipse far wider than the
// circle fx·tan β / axis_x, so support and coverage are measured on the cone itself. A
// circle there put the disc outside the image (no outline expected, no blue covered) and
// lost every such marble.
TEST(CameraMarbles, ASliverOfAMarbleBeyondTheSideIsFound) {
  const double half_fov = 1.047 / 2;
  const double fx = SyntheticImage().fx;
  for (const auto& [distance, sliver_px] :
       {std::pair{1.8, 8.0}, {2.2, 6.0}, {3.0, 6.0}, {4.5, 5.0}}) {
    for (double side : {1.0, -1.0}) {
      // The marble's outer edge `sliver_px` inside the image's side.
      const double bearing = side * (half_fov + std::asin(0.5 / distance) - sliver_px / fx);
      SyntheticImage image;
      image.drawMarble(distance, bearing);
      CameraMarbleDetector detector;
      const auto found = detector.detect(image.frame(), Pose2D{});
      ASSERT_EQ(found.size(), 1u) << distance << " " << bearing;
      EXPECT_TRUE(found[0].touches_border);
      EXPECT_NEAR(distanceOf(found[0]), distance, 0.03 * distance) << bearing;
      const double horizontal = std::sqrt(distance * distance - 0.15 * 0.15);
      const Vec2 truth(0.2 + horizontal * std::cos(bearing), horizontal * std::sin(bearing));
      EXPECT_LT((found[0].robot - truth).norm(), 0.1) << distance << " " << bearing;
    }
  }
}

// Frames the simulator rendered (bigworld, tuning seeds; test/perception/data), where what a
// marble's cone left of its blob's contour was fitted by a second, nearer cone: one that
// would hide the first marble's outline, which was seen. The true marbles are at 5.871 m
// (and one at 17 m, beyond the camera's range) and at 5.410 m and about 3.5 m.
cv::Mat renderedFrame(const std::string& name) {
  cv::Mat bgr = cv::imread(std::string(test_paths::kSourceDir) + "/test/perception/data/" + name);
  cv::Mat rgb;
  if (!bgr.empty()) cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

TEST(CameraMarbles, NoNearerConeOverAMarbleItWouldHide) {
  SyntheticImage image;
  image.rgb = renderedFrame("marble_before_a_far_one.png");
  ASSERT_FALSE(image.rgb.empty());
  CameraMarbleDetector detector;
  auto found = detector.detect(image.frame(), Pose2D{});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].distance, 5.871, 0.05 * 5.871);

  image.rgb = renderedFrame("marble_at_the_side_before_a_wall.png");
  ASSERT_FALSE(image.rgb.empty());
  found = detector.detect(image.frame(), Pose2D{});
  ASSERT_EQ(found.size(), 2u);
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return a.distance < b.distance; });
  EXPECT_NEAR(found[0].distance, 3.5, 0.1 * 3.5);
  EXPECT_NEAR(found[1].distance, 5.410, 0.05 * 5.410);
}

// A far marble behind a near one, of which only a crescent shows: once the near cone has
// taken its inliers, the triples are drawn from the contour that remains (the crescent's
// outer arc), not spread over the whole blob, whose gaps would jump off the short arc.
TEST(CameraMarbles, CrescentOfAHiddenMarbleIsFound) {
  struct Case {
    double far_d, near_d, near_b, shown;  // shown: of the far radius, beyond the near disc
  };
  for (const Case& k : {Case{6.0, 3.0, -0.1, 0.4}, Case{5.0, 2.6, 0.05, 0.5},
                        Case{8.0, 4.0, 0.1, 0.3}, Case{7.0, 2.2, -0.05, 0.5}}) {
    const double beta_far = std::asin(0.5 / k.far_d), beta_near = std::asin(0.5 / k.near_d);
    const double far_b = k.near_b + beta_near - (1.0 - k.shown) * beta_far;
    SyntheticImage image;
    image.drawMarble(k.far_d, far_b);
    image.drawMarble(k.near_d, k.near_b);
    CameraMarbleDetector detector;
    auto found = detector.detect(image.frame(), Pose2D{});
    ASSERT_EQ(found.size(), 2u) << k.far_d;
    std::sort(found.begin(), found.end(),
              [](const auto& a, const auto& b) { return a.distance < b.distance; });
    EXPECT_NEAR(found[0].distance, k.near_d, 0.03 * k.near_d);
    EXPECT_NEAR(found[1].distance, k.far_d, 0.06 * k.far_d);
    EXPECT_NEAR(found[1].bearing,
                std::atan2(k.far_d * std::sin(far_b), 0.2 + k.far_d * std::cos(far_b)), 0.01);
  }
}

// Two marbles side by side at the same distance, overlapping by half a radius: two cones of
// one blob, each with its own centre.
TEST(CameraMarbles, OverlappingTwinsAreSeparated) {
  SyntheticImage image;
  const double d = 4.0, beta = std::asin(0.5 / d);
  image.drawMarble(d + 0.6, 0.75 * beta);
  image.drawMarble(d, -0.75 * beta);
  CameraMarbleDetector detector;
  auto found = detector.detect(image.frame(), Pose2D{});
  ASSERT_EQ(found.size(), 2u);
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return a.distance < b.distance; });
  EXPECT_NEAR(found[0].distance, d, 0.03 * d);
  EXPECT_NEAR(found[1].distance, d + 0.6, 0.05 * (d + 0.6));
}

// blueMaskRow's vector loop (16 pixels at a time) and its scalar tail give the same mask
// for every RGB colour: which of them handles a pixel never matters. With the shipped
// window, and with the widest one (hue 90..150, any saturation and value), whose edges
// are the colours where blue ties with red or green.
TEST(CameraMarbles, TheVectorAndScalarBlueTestsAgree) {
  CameraMarbleConfig widest;
  widest.hue_min = 90, widest.hue_max = 150, widest.sat_min = 0, widest.val_min = 0;
  for (const CameraMarbleConfig& config : {CameraMarbleConfig{}, widest}) {
    std::vector<std::uint8_t> row(3 * 256), vector_mask(256), scalar_mask(256);
    long differ = 0, blue = 0;
    for (int r = 0; r < 256; ++r) {
      for (int g = 0; g < 256; ++g) {
        for (int b = 0; b < 256; ++b) {
          row[3 * b] = std::uint8_t(r), row[3 * b + 1] = std::uint8_t(g),
                  row[3 * b + 2] = std::uint8_t(b);
        }
        blueMaskRow(config, row.data(), vector_mask.data(), 256);  // 16 vector steps
        for (int b = 0; b < 256; ++b) blueMaskRow(config, row.data() + 3 * b, &scalar_mask[b], 1);
        differ += vector_mask != scalar_mask;
        blue += std::count_if(scalar_mask.begin(), scalar_mask.end(), [](auto m) { return m; });
      }
    }
    EXPECT_EQ(differ, 0) << "rows of 256 colours that differ, hue from " << config.hue_min;
    EXPECT_GT(blue, 100000);
  }
}

// The blue test from RGB equals OpenCV's HSV threshold (cvtColor, inRange) but where OpenCV
// rounds H or S to the window's edge; rows of 250 pixels run the vector part and the tail.
TEST(CameraMarbles, BlueTestIsOpenCvsHsvWindow) {
  const CameraMarbleConfig config;
  // Every colour on a grid of step 5, in rows of 250 pixels.
  cv::Mat rgb(52 * 52 * 52 / 250 + 1, 250, CV_8UC3, cv::Scalar(0, 0, 0));
  for (int k = 0; k < 52 * 52 * 52; ++k) {
    rgb.at<cv::Vec3b>(k / 250, k % 250) =
        cv::Vec3b(uchar(5 * (k / 2704)), uchar(5 * (k / 52 % 52)), uchar(5 * (k % 52)));
  }
  cv::Mat hsv, expected;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  cv::inRange(hsv, cv::Scalar(config.hue_min, config.sat_min, config.val_min),
              cv::Scalar(config.hue_max, 255, 255), expected);
  cv::Mat mask(rgb.rows, rgb.cols, CV_8U);
  for (int y = 0; y < rgb.rows; ++y) blueMaskRow(config, rgb.ptr(y), mask.ptr(y), rgb.cols);
  int blue = 0, differ = 0;
  for (int y = 0; y < rgb.rows; ++y) {
    for (int x = 0; x < rgb.cols; ++x) {
      blue += expected.at<uchar>(y, x) != 0;
      if (expected.at<uchar>(y, x) == mask.at<uchar>(y, x)) continue;
      ++differ;
      const cv::Vec3b h = hsv.at<cv::Vec3b>(y, x);
      const bool at_edge =
          std::abs(h[0] - config.hue_min) <= 1 || std::abs(h[0] - config.hue_max) <= 1 ||
          std::abs(h[1] - config.sat_min) <= 1 || std::abs(h[2] - config.val_min) <= 1;
      EXPECT_TRUE(at_edge) << rgb.at<cv::Vec3b>(y, x) << " HSV " << h;
    }
  }
  EXPECT_GT(blue, 5000);
  EXPECT_LT(differ, blue / 20);
  // The renderer's shaded blue, and its greys.
  for (int v = 0; v < 256; ++v) {
    const std::uint8_t shaded[3] = {0, 0, std::uint8_t(v)},
                       grey[3] = {std::uint8_t(v), std::uint8_t(v), std::uint8_t(v)};
    std::uint8_t out = 0;
    blueMaskRow(config, shaded, &out, 1);
    EXPECT_EQ(out != 0, v >= config.val_min) << v;
    blueMaskRow(config, grey, &out, 1);
    EXPECT_EQ(out, 0) << v;
  }
}

// A marble seen through a slot between two walls: a band of 0.8 radius across.
TEST(CameraMarbles, NarrowSliverBetweenWallsIsMeasured) {
  SyntheticImage image;
  image.drawMarble(3.0, 0.0);
  const cv::Vec3d c = image.project(3.0, 0.0);
  // Walls hide all but columns [c - 0.6 r, c + 0.2 r): the blob is a band 0.8 r wide.
  cv::rectangle(image.rgb, cv::Point(0, 0), cv::Point(int(c[0] - 0.6 * c[2]) - 1, 239),
                cv::Scalar(90, 90, 90), cv::FILLED);
  cv::rectangle(image.rgb, cv::Point(int(c[0] + 0.2 * c[2]), 0), cv::Point(319, 239),
                cv::Scalar(120, 120, 120), cv::FILLED);
  CameraMarbleDetector detector;
  const auto found = detector.detect(image.frame(), Pose2D{});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].distance, 3.0, 0.05 * 3.0);
}

// The mask is first computed on every fourth row, then at full resolution in a box around
// each blob, grown until its rim holds no blue: a one-pixel line off the marble, on a row
// between the coarse ones, running to the image border, is part of the blob, so the blob
// touches the border (a box that did not grow would cut the line off).
TEST(CameraMarbles, BlobBoxGrowsToTheWholeBlob) {
  SyntheticImage image;
  image.drawMarble(3.0, 0.1);
  const cv::Vec3d c = image.project(3.0, 0.1);
  const int row = 4 * static_cast<int>(c[1] / 4) + 2;  // not a coarse row
  cv::line(image.rgb, cv::Point(int(c[0]), row), cv::Point(319, row), cv::Scalar(0, 0, 204));
  CameraMarbleDetector detector;
  const auto found = detector.detect(image.frame(), Pose2D{});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_TRUE(found[0].touches_border);
  EXPECT_NEAR(found[0].distance, 3.0, 0.05 * 3.0);
}

}  // namespace
}  // namespace marblebot::perception
