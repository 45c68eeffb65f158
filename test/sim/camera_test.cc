#include "sim/camera.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "test/sim/sensor_worlds.h"

namespace marblebot::sim {
namespace {

using testing::makeGrid;

// A 40 m free square at 10 cm cells, plus whatever `extra` makes wall.
GridMap openWorld(const std::function<bool(double, double)>& extra = {}) {
  return makeGrid(400, 400, 0.1, Vec2(-20, -20), [&](double x, double y) {
    return std::abs(x) > 19.0 || std::abs(y) > 19.0 || (extra && extra(x, y));
  });
}

// The robot pose that puts the camera at the world origin, looking along +x.
Pose2D cameraAtOrigin(const CameraConfig& config) { return {-config.mount_x, 0.0, 0.0}; }

bool isBlue(const RgbImage& image, int u, int v) {
  const std::uint8_t* p = &image.rgb[3 * (static_cast<std::size_t>(v) * image.width + u)];
  return p[2] >= 40 && p[2] > p[0] + 30 && p[2] > p[1] + 30;
}

struct Blob {
  int count = 0;
  double u_mean = 0, v_mean = 0;
  int u_min = 1 << 30, u_max = -1, v_min = 1 << 30, v_max = -1;
};

Blob blueBlob(const RgbImage& image) {
  Blob b;
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      if (!isBlue(image, u, v)) continue;
      ++b.count;
      b.u_mean += u, b.v_mean += v;
      b.u_min = std::min(b.u_min, u), b.u_max = std::max(b.u_max, u);
      b.v_min = std::min(b.v_min, v), b.v_max = std::max(b.v_max, v);
    }
  }
  if (b.count > 0) b.u_mean /= b.count, b.v_mean /= b.count;
  return b;
}

// Pixel (u, v)'s ray in the camera frame (X forward, Y left, Z up), at unit depth.
Eigen::Vector3d pixelRay(const CameraConfig& config, int u, int v) {
  return {1.0, -(u - config.cx()) / config.fx(), -(v - config.cy()) / config.fy()};
}

// Half the extent of a sphere's image along one axis, from the two tangent planes through
// that axis (the sphere's exact projection): depth `along`, offset `across`.
double projectedHalfExtent(double along, double across, double radius, double focal) {
  const double mid = std::atan2(across, along);
  const double half = std::asin(radius / std::hypot(along, across));
  return 0.5 * focal * (std::tan(mid + half) - std::tan(mid - half));
}

// Offset of the centre of that extent from the projected sphere centre: perspective
// pushes an off-axis sphere's image outwards (about 2.7 px at 3 m ahead, 1 m aside).
double projectedCentreShift(double along, double across, double radius, double focal) {
  const double mid = std::atan2(across, along);
  const double half = std::asin(radius / std::hypot(along, across));
  return -focal * (0.5 * (std::tan(mid + half) + std::tan(mid - half)) - across / along);
}

TEST(CameraTest, Intrinsics) {
  const CameraConfig config;
  EXPECT_NEAR(config.fx(), 160.0 / std::tan(0.5235), 1e-9);
  EXPECT_NEAR(config.fx(), 277.1, 0.1);
  EXPECT_EQ(config.fy(), config.fx());
  EXPECT_EQ(config.cx(), 160.0);
  EXPECT_EQ(config.cy(), 120.0);
}

TEST(CameraTest, NoMarbleNoBluePixel) {
  const GridMap grid = openWorld([](double x, double y) { return x > 5 && y > -2 && y < 1; });
  const CameraConfig config;
  RgbImage image;
  renderCamera(Scene{&grid, 2.0, {}}, Pose2D{0.0, 0.0, 0.2}, config, &image);
  ASSERT_EQ(image.width, 320);
  ASSERT_EQ(image.height, 240);
  ASSERT_EQ(image.rgb.size(), 320u * 240u * 3u);
  EXPECT_EQ(blueBlob(image).count, 0);
}

TEST(CameraTest, MarbleIsABlueDiscAtItsProjection) {
  const GridMap grid = openWorld();
  const CameraConfig config;
  const double r = 0.5;
  // Camera-frame positions (forward, left) of the marble's centre.
  const std::vector<Vec2> places = {{4.0, 0.0}, {4.0, 0.8}, {4.0, -1.0},
                                    {6.0, 0.3}, {2.5, 0.0}, {8.0, -2.0}};
  for (const Vec2& at : places) {
    RgbImage image;
    renderCamera(Scene{&grid, 2.0, {{1, at, r}}}, cameraAtOrigin(config), config, &image);
    const Blob blob = blueBlob(image);
    const double z = r - config.mount_height;
    const double u = config.cx() - config.fx() * at.y() / at.x();
    const double v = config.cy() - config.fy() * z / at.x();
    ASSERT_GT(blob.count, 0) << at.transpose();
    EXPECT_NEAR(blob.u_mean, u, 2.0) << at.transpose();
    EXPECT_NEAR(blob.v_mean, v, 2.0) << at.transpose();
    // Stricter: the centre of the exact projection (within half a pixel).
    EXPECT_NEAR(blob.u_mean, u + projectedCentreShift(at.x(), at.y(), r, config.fx()), 0.5);
    EXPECT_NEAR(blob.v_mean, v + projectedCentreShift(at.x(), z, r, config.fy()), 0.5);
    const double expected_w = projectedHalfExtent(at.x(), at.y(), r, config.fx());
    const double expected_h = projectedHalfExtent(at.x(), z, r, config.fy());
    EXPECT_NEAR(0.5 * (blob.u_max - blob.u_min + 1), expected_w, 2.0) << at.transpose();
    EXPECT_NEAR(0.5 * (blob.v_max - blob.v_min + 1), expected_h, 2.0) << at.transpose();
    // A disc: its area matches the ellipse of those half-extents (filled, not a ring).
    EXPECT_NEAR(blob.count, std::numbers::pi * expected_w * expected_h,
                0.05 * std::numbers::pi * expected_w * expected_h)
        << at.transpose();
  }
}

// The shading of docs/sim-sensors.md, per pixel: colour · (0.3 + 0.7·max(0, n·l)),
// rounded, with n the sphere's normal at the pixel's hit (from the truth's depth) and l
// normalize(−0.3, −0.5, 1) in the world frame, turned into the camera's. Looking east from
// the marble's west or south-west, the side the light comes from, the camera sees both its
// lit pole (the full colour) and its unlit underside (the ambient share alone).
TEST(CameraTest, AMarblesShadeIsLambertPlusAmbientRounded) {
  const GridMap grid = openWorld();
  const CameraConfig config;
  const Eigen::Vector3d world_light = Eigen::Vector3d(-0.3, -0.5, 1.0).normalized();
  const double r = 0.5;
  for (const double heading : {0.0, 2.0}) {
    const Vec2 forward(std::cos(heading), std::sin(heading)), left(-forward.y(), forward.x());
    const Pose2D robot{-config.mount_x * forward.x(), -config.mount_x * forward.y(), heading};
    const Eigen::Vector3d light(world_light.head<2>().dot(forward), world_light.head<2>().dot(left),
                                world_light.z());
    for (const Vec2& at : {Vec2(3.0, 0.0), Vec2(2.5, 1.0), Vec2(3.0, 1.2), Vec2(5.0, 2.0)}) {
      const SceneMarble marble{1, at.x() * forward + at.y() * left, r};
      RgbImage image;
      CameraTruth truth;
      renderCamera(Scene{&grid, 2.0, {marble}}, robot, config, &image, &truth);
      const Eigen::Vector3d centre(at.x(), at.y(), r - config.mount_height);  // camera frame
      int pixels = 0, exact = 0, brightest = 0, darkest = 255;
      for (int v = 0; v < config.height; ++v) {
        for (int u = 0; u < config.width; ++u) {
          const std::size_t i = static_cast<std::size_t>(v) * config.width + u;
          if (truth.marble_id[i] != 1) continue;
          const Eigen::Vector3d ray = pixelRay(config, u, v);
          const Eigen::Vector3d normal = (truth.depth[i] * ray - centre) / r;
          const double shade = 0.3 + 0.7 * std::max(0.0, normal.dot(light));
          const int expected = static_cast<int>(std::lround(204.0 * shade));
          const std::uint8_t* rgb = &image.rgb[3 * i];
          ASSERT_EQ(rgb[0], 0);
          ASSERT_EQ(rgb[1], 0);
          ASSERT_LE(std::abs(rgb[2] - expected), 1) << "pixel " << u << ", " << v;
          ++pixels;
          exact += rgb[2] == expected;
          brightest = std::max<int>(brightest, rgb[2]);
          darkest = std::min<int>(darkest, rgb[2]);
        }
      }
      ASSERT_GT(pixels, 1000) << at.transpose();
      EXPECT_GT(exact, 0.99 * pixels) << at.transpose();  // a float depth may tip a rounding
      if (heading != 0.0) continue;
      EXPECT_EQ(brightest, 204) << at.transpose();
      EXPECT_EQ(darkest, 61) << at.transpose();  // round(0.3 · 204)
    }
  }
}

TEST(CameraTest, MarbleFollowsTheRobotPose) {
  // The same relative geometry from a rotated, translated robot gives the same picture.
  const GridMap grid = openWorld();
  const CameraConfig config;
  const Pose2D robot{3.0, -2.0, 2.0};
  const Vec2 world = toParent(compose(robot, Pose2D{config.mount_x, 0, 0}), Vec2(4.0, 0.5));
  RgbImage moved, reference;
  renderCamera(Scene{&grid, 2.0, {{1, world, 0.5}}}, robot, config, &moved);
  renderCamera(Scene{&grid, 2.0, {{1, Vec2(4.0, 0.5), 0.5}}}, cameraAtOrigin(config), config,
               &reference);
  const Blob a = blueBlob(moved), b = blueBlob(reference);
  ASSERT_GT(a.count, 0);
  EXPECT_NEAR(a.u_mean, b.u_mean, 0.5);
  EXPECT_NEAR(a.v_mean, b.v_mean, 0.5);
  EXPECT_NEAR(a.count, b.count, 0.02 * b.count);
}

TEST(CameraTest, MarbleBehindAWallDoesNotAppear) {
  const auto slab = [](double x, double y) { return x > 2.0 && x < 2.3 && std::abs(y) < 3.0; };
  const GridMap walled = openWorld(slab);
  const GridMap open = openWorld();
  const CameraConfig config;
  for (const Vec2& at : {Vec2(5.0, 0.0), Vec2(3.0, 1.0), Vec2(8.0, -1.5)}) {
    RgbImage image;
    renderCamera(Scene{&open, 2.0, {{1, at, 0.5}}}, cameraAtOrigin(config), config, &image);
    EXPECT_GT(blueBlob(image).count, 100) << "control, " << at.transpose();
    renderCamera(Scene{&walled, 2.0, {{1, at, 0.5}}}, cameraAtOrigin(config), config, &image);
    EXPECT_EQ(blueBlob(image).count, 0) << at.transpose();
  }
}

TEST(CameraTest, MarblePartlyBehindAWallEdgeIsCut) {
  // A wall ending at y = 0 hides the marble's right half (y < 0 is to the right).
  const GridMap grid = openWorld([](double x, double y) { return x > 2.0 && x < 2.3 && y < 0; });
  const GridMap open = openWorld();
  const CameraConfig config;
  RgbImage cut, whole;
  const Scene scene_cut{&grid, 2.0, {{1, Vec2(5.0, 0.0), 0.5}}};
  renderCamera(scene_cut, cameraAtOrigin(config), config, &cut);
  renderCamera(Scene{&open, 2.0, {{1, Vec2(5.0, 0.0), 0.5}}}, cameraAtOrigin(config), config,
               &whole);
  const Blob c = blueBlob(cut), w = blueBlob(whole);
  EXPECT_NEAR(c.count, 0.5 * w.count, 0.05 * w.count);
  EXPECT_LE(c.u_max, static_cast<int>(config.cx()));
  EXPECT_EQ(c.u_min, w.u_min);
}

// Renders `marble` from `robot` in `open`, the walls of `walled` without it, and both, and
// checks each pixel of the third against the first two: the marble shows exactly where the
// sphere is nearer than the walls' background. Returns {pixels shown, pixels in the open}.
std::pair<int, int> expectMarbleShownWhereNearer(const GridMap& open, const GridMap& walled,
                                                 const SceneMarble& marble, const Pose2D& robot) {
  const CameraConfig config;
  RgbImage image;
  CameraTruth alone, background, both;
  renderCamera(Scene{&open, 2.0, {marble}}, robot, config, &image, &alone);
  renderCamera(Scene{&walled, 2.0, {}}, robot, config, &image, &background);
  renderCamera(Scene{&walled, 2.0, {marble}}, robot, config, &image, &both);
  int shown = 0, in_the_open = 0;
  for (std::size_t i = 0; i < alone.marble_id.size(); ++i) {
    if (alone.marble_id[i] != 1) {
      EXPECT_EQ(both.marble_id[i], -1) << "camera y " << robot.y << ", pixel " << i;
      continue;
    }
    ++in_the_open;
    if (std::abs(alone.depth[i] - background.depth[i]) < 1e-4f) continue;  // a tie
    const bool nearer = alone.depth[i] < background.depth[i];
    EXPECT_EQ(both.marble_id[i], nearer ? 1 : -1) << "camera y " << robot.y << ", pixel " << i;
    shown += nearer;
  }
  return {shown, in_the_open};
}

// The cull of a marble behind the walls only skips work: a marble's pixels are those where
// the sphere is nearer than the background, whatever part the wall hides. The camera steps
// sideways 4 mm at a time, so the edge of a wall 2 m away sweeps across a marble 5 m away
// a third of a pixel a step, from all of it hidden to none.
TEST(CameraTest, AMarbleShowsWhereverItIsNearerThanTheWalls) {
  const GridMap walled = openWorld([](double x, double y) { return x > 2.0 && x < 2.3 && y > 0; });
  const GridMap open = openWorld();
  int partly_hidden = 0;
  for (int step = -100; step <= 100; ++step) {
    Pose2D robot = cameraAtOrigin(CameraConfig{});
    robot.y = 0.004 * step;
    const auto [shown, in_the_open] =
        expectMarbleShownWhereNearer(open, walled, {1, Vec2(5.0, 0.0), 0.5}, robot);
    partly_hidden += shown > 0 && shown < in_the_open;
  }
  EXPECT_GT(partly_hidden, 50);  // the sweep crossed the marble
}

// The same where the image's right edge cuts the marble and a wall 1.5 m away hides all of
// it but the last columns. With the camera 5.5–6.1 cm left of the origin the wall's end
// (y = −0.8, a cell edge) lies between the rays of the last two columns (318 and 319), and
// the marble, centred on column 319's ray at 5 m, shows in column 319 alone.
TEST(CameraTest, AMarbleCutByTheImageEdgeShowsInTheLastColumn) {
  const GridMap walled =
      openWorld([](double x, double y) { return x > 1.5 && x < 1.8 && y > -0.8; });
  const GridMap open = openWorld();
  const CameraConfig config;
  const double a = -(config.width - 1 - config.cx()) / config.fx();  // column 319's ray
  const double angle = std::atan(a);
  int last_column_only = 0;
  for (int step = 0; step <= 32; ++step) {
    Pose2D robot = cameraAtOrigin(config);
    robot.y = 0.050 + 0.0005 * step;
    const SceneMarble marble{1, Vec2(5.0 * std::cos(angle), robot.y + 5.0 * std::sin(angle)), 0.5};
    const auto [shown, in_the_open] = expectMarbleShownWhereNearer(open, walled, marble, robot);
    last_column_only += shown > 0 && shown < 0.1 * in_the_open;
  }
  EXPECT_GT(last_column_only, 0);
}

// A small marble pushed into a wall's foot (as a contact may press it a little): its
// pixels are only those in front of the wall's face, down to the wall's lowest row, where
// the floor beyond the face is hidden too. The marble steps 1 mm at a time through the
// band of floor that the wall's lowest row would show without the wall. A frame drawn
// without truth (the simulator's, which tests the background per pixel instead of
// reading it back from the truth's depth) is the same image as one drawn with it.
TEST(CameraTest, AMarblePressedIntoAWallsFootShowsOnlyInFrontOfTheFace) {
  const GridMap walled = openWorld([](double x, double y) { return x > 2.0 && x < 2.3 && y > -3; });
  const GridMap open = openWorld();
  const CameraConfig config;
  int hidden_in_part = 0;
  for (int step = 0; step <= 60; ++step) {
    const SceneMarble marble{1, Vec2(1.99 + 0.001 * step, 0.0), 0.02};
    const auto [shown, in_the_open] =
        expectMarbleShownWhereNearer(open, walled, marble, cameraAtOrigin(config));
    hidden_in_part += shown < in_the_open;
    RgbImage with_truth, without;
    CameraTruth truth;
    const Scene scene{&walled, 2.0, {marble}};
    renderCamera(scene, cameraAtOrigin(config), config, &with_truth, &truth);
    renderCamera(scene, cameraAtOrigin(config), config, &without);
    EXPECT_TRUE(with_truth.rgb == without.rgb) << "marble at x " << marble.position.x();
  }
  EXPECT_GT(hidden_in_part, 10);
}

// A frame drawn without truth keeps its depths in a buffer of the thread's, reused by the
// next frame: what a nearer marble left there must not hide a farther one drawn later at
// the same pixels. Each later frame equals the one drawn with truth (a fresh buffer).
TEST(CameraTest, AFrameWithoutTruthForgetsTheLastFramesDepths) {
  const GridMap grid = openWorld();
  const CameraConfig config;
  const Pose2D robot = cameraAtOrigin(config);
  for (const Vec2& far : {Vec2(5.0, 0.0), Vec2(6.0, 0.8), Vec2(4.0, -0.6)}) {
    RgbImage near_image, without, with_truth;
    renderCamera(Scene{&grid, 2.0, {{1, Vec2(2.0, 0.0), 0.6}}}, robot, config, &near_image);
    const Scene later{&grid, 2.0, {{2, far, 0.5}}};
    renderCamera(later, robot, config, &without);
    CameraTruth truth;
    renderCamera(later, robot, config, &with_truth, &truth);
    EXPECT_TRUE(without.rgb == with_truth.rgb) << far.transpose();
  }
}

TEST(CameraTest, NearerMarbleOccludesTheFarther) {
  const GridMap grid = openWorld();
  const CameraConfig config;
  const SceneMarble near{1, Vec2(3.0, 0.0), 0.5};
  const SceneMarble far{2, Vec2(6.0, 0.6), 0.5};
  const Pose2D robot = cameraAtOrigin(config);
  RgbImage image, swapped, alone_near, alone_far;
  CameraTruth truth, truth_near, truth_far;
  renderCamera(Scene{&grid, 2.0, {near, far}}, robot, config, &image, &truth);
  renderCamera(Scene{&grid, 2.0, {far, near}}, robot, config, &swapped);
  renderCamera(Scene{&grid, 2.0, {near}}, robot, config, &alone_near, &truth_near);
  renderCamera(Scene{&grid, 2.0, {far}}, robot, config, &alone_far, &truth_far);
  EXPECT_EQ(image.rgb, swapped.rgb);  // drawing order does not matter

  int overlap = 0, far_visible = 0, far_alone = 0;
  for (std::size_t i = 0; i < truth.marble_id.size(); ++i) {
    const bool n = truth_near.marble_id[i] == 1, f = truth_far.marble_id[i] == 2;
    if (n && f) {
      ++overlap;
      ASSERT_EQ(truth.marble_id[i], 1) << "pixel " << i;
      ASSERT_LT(truth.depth[i], truth_far.depth[i]);
    }
    far_alone += f;
    far_visible += truth.marble_id[i] == 2;
  }
  EXPECT_GT(overlap, 200);
  EXPECT_GT(far_visible, 100);
  EXPECT_EQ(far_visible, far_alone - overlap);

  // Depth at the pixel of the near marble's centre: the analytic ray–sphere distance.
  const int u = static_cast<int>(config.cx()),
            v = static_cast<int>(std::lround(config.cy() - config.fy() * 0.15 / 3.0));
  const double b = -(v - config.cy()) / config.fy();
  const Eigen::Vector3d ray(1.0, 0.0, b), centre(3.0, 0.0, 0.15);
  const double dp = ray.dot(centre), dd = ray.squaredNorm();
  const double s = (dp - std::sqrt(dp * dp - dd * (centre.squaredNorm() - 0.25))) / dd;
  EXPECT_NEAR(truth.depth[static_cast<std::size_t>(v) * config.width + u], s, 1e-5);
  EXPECT_TRUE(isBlue(image, u, v));
}

TEST(CameraTest, WallTopRowMatchesProjection) {
  const CameraConfig config;
  for (const double distance : {4.0, 5.0, 7.3, 12.0}) {
    const GridMap grid = openWorld([&](double x, double) { return x > distance; });
    RgbImage image;
    CameraTruth truth;
    renderCamera(Scene{&grid, 2.0, {}}, cameraAtOrigin(config), config, &image, &truth);
    const int u = static_cast<int>(config.cx());  // the column on the optical axis
    const double top = config.cy() - config.fy() * (2.0 - config.mount_height) / distance;
    const double bottom = config.cy() + config.fy() * config.mount_height / distance;
    int first_wall = -1, last_wall = -1;
    for (int v = 0; v < config.height; ++v) {
      const std::size_t i = static_cast<std::size_t>(v) * config.width + u;
      if (std::abs(truth.depth[i] - distance) < 1e-6) {
        if (first_wall < 0) first_wall = v;
        last_wall = v;
      }
    }
    EXPECT_NEAR(first_wall, top, 1.0) << distance;
    EXPECT_NEAR(last_wall, bottom, 1.0) << distance;
    // Above: the ceiling colour; at the top row: a wall grey.
    const std::uint8_t* above =
        &image.rgb[3 * (static_cast<std::size_t>(first_wall - 1) * config.width + u)];
    const std::uint8_t* wall =
        &image.rgb[3 * (static_cast<std::size_t>(first_wall) * config.width + u)];
    EXPECT_NE(above[0], wall[0]);
    EXPECT_EQ(wall[0], wall[1]);
    EXPECT_EQ(wall[1], wall[2]);
  }
}

TEST(CameraTest, WallGreysTellTheFacesApartAndFadeWithDistance) {
  const CameraConfig config;
  const Pose2D east = cameraAtOrigin(config);
  const Pose2D north{0.0, -config.mount_x, std::numbers::pi / 2};
  auto centreGrey = [&](const GridMap& grid, const Pose2D& robot) {
    RgbImage image;
    renderCamera(Scene{&grid, 2.0, {}}, robot, config, &image);
    return image.rgb[3 * (static_cast<std::size_t>(config.cy()) * config.width + 160)];
  };
  const GridMap x_wall_5 = openWorld([](double x, double) { return x > 5.0; });
  const GridMap x_wall_10 = openWorld([](double x, double) { return x > 10.0; });
  const GridMap y_wall_5 = openWorld([](double, double y) { return y > 5.0; });
  const int x5 = centreGrey(x_wall_5, east), x10 = centreGrey(x_wall_10, east);
  const int y5 = centreGrey(y_wall_5, north);
  EXPECT_EQ(x5, 136);  // 170 / (1 + 5/20)
  EXPECT_EQ(y5, 104);  // 130 / (1 + 5/20)
  EXPECT_LT(x10, x5);
}

TEST(CameraTest, NonFinitePoseGivesABlankFrame) {
  const GridMap grid = openWorld();
  const CameraConfig config;
  RgbImage image;
  CameraTruth truth;
  renderCamera(Scene{&grid, 2.0, {{1, Vec2(4, 0), 0.5}}}, Pose2D{std::nan(""), 0, 0}, config,
               &image, &truth);
  ASSERT_EQ(image.rgb.size(), 320u * 240u * 3u);
  EXPECT_EQ(blueBlob(image).count, 0);
  for (std::size_t i = 1; i < 320u * 240u; ++i) ASSERT_EQ(image.rgb[3 * i], image.rgb[0]);
  for (int id : truth.marble_id) ASSERT_EQ(id, -1);
}

TEST(CameraTest, WallTallerThanTheViewFillsTheColumn) {
  const CameraConfig config;
  // Half a metre away the 2 m wall covers the whole column.
  const GridMap grid = openWorld([](double x, double) { return x > 0.5; });
  CameraTruth truth;
  RgbImage image;
  renderCamera(Scene{&grid, 2.0, {}}, cameraAtOrigin(config), config, &image, &truth);
  for (int v = 0; v < config.height; ++v) {
    EXPECT_NEAR(truth.depth[static_cast<std::size_t>(v) * config.width + 160], 0.5, 1e-6);
  }
}

// The pixels a sphere covers, by a ray-sphere test of each pixel's ray (the camera at the
// origin, height `lens`): the truth for marbles the projection's shortcuts might miss.
int pixelsOnTheSphere(const CameraConfig& config, const Eigen::Vector3d& centre, double r) {
  int covered = 0;
  for (int v = 0; v < config.height; ++v) {
    for (int u = 0; u < config.width; ++u) {
      const Eigen::Vector3d ray = pixelRay(config, u, v);
      const double t = ray.dot(centre) / ray.squaredNorm();
      covered += t > 0 && (t * ray - centre).norm() < r;
    }
  }
  return covered;
}

// The pixels a lone marble of radius r at `at` (on the floor of `grid`) shows in a frame
// from the camera at the origin, by the frame's truth.
int pixelsShown(const GridMap& grid, const CameraConfig& config, const Vec2& at, double r) {
  RgbImage image;
  CameraTruth truth;
  renderCamera(Scene{&grid, 2.0, {{1, at, r}}}, cameraAtOrigin(config), config, &image, &truth);
  return static_cast<int>(std::count(truth.marble_id.begin(), truth.marble_id.end(), 1));
}

// A marble cut by the image's left or right side, down to a sliver of a few pixels or
// none: its pixels are exactly those whose rays meet its sphere (the column bounds of each
// row band reach the image's edge columns).
TEST(CameraTest, AMarbleCutByTheImagesSideShowsEveryPixelItsSphereDoes) {
  const GridMap grid = openWorld();
  const CameraConfig config;
  const double r = 0.5;
  int slivers = 0;
  for (const double dist : {3.0, 6.0}) {
    // Bearings from 4 mrad inside the tangent on the image's edge to 4 mrad outside it.
    for (double extra = -0.004; extra < 0.004; extra += 0.0005) {
      const double bearing = std::atan(config.cx() / config.fx()) + std::asin(r / dist) + extra;
      for (const int side : {1, -1}) {
        const Vec2 at = dist * Vec2(std::cos(bearing), side * std::sin(bearing));
        const Eigen::Vector3d centre(at.x(), at.y(), r - config.mount_height);
        const int expected = pixelsOnTheSphere(config, centre, r);
        EXPECT_EQ(pixelsShown(grid, config, at, r), expected)
            << "at " << dist << " m, " << extra << " rad, side " << side;
        slivers += expected > 0 && expected < 40;
      }
    }
  }
  EXPECT_GT(slivers, 10);
}

// A big marble just beside the lens: the camera lies within its radius of the centre in
// the vertical plane along the axis (every row may be covered), though the sphere is
// mostly outside the view. Its pixels are still every pixel whose ray meets it.
TEST(CameraTest, AMarbleBesideTheLensCoversEveryPixelItsSphereDoes) {
  const GridMap grid = openWorld();
  const CameraConfig config;
  const double r = 0.5;
  for (const Vec2& at : {Vec2(0.3, 0.45), Vec2(0.2, -0.5), Vec2(0.35, 0.6)}) {
    const Eigen::Vector3d centre(at.x(), at.y(), r - config.mount_height);
    ASSERT_LT(std::hypot(centre.x(), centre.z()), r);  // within the slab of the rows
    ASSERT_GT(centre.norm(), r);                       // the lens outside the sphere
    const int expected = pixelsOnTheSphere(config, centre, r);
    ASSERT_GT(expected, 1000) << at.transpose();
    EXPECT_NEAR(pixelsShown(grid, config, at, r), expected, 0.01 * expected) << at.transpose();
  }
}

}  // namespace
}  // namespace marblebot::sim
