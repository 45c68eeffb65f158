// marblebot-sim-sensors-pictures: renders one camera frame and one lidar scan of a small
// built-in scene (or of a world file) and writes them as PNGs, for docs/sim-sensors.md
// and for looking at what the sensors see. Offline: no LCM.
#include <cmath>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <random>

#include "common/cli.h"
#include "common/world.h"
#include "sim/camera.h"
#include "sim/lidar.h"
#include "test/sim/sensor_worlds.h"

namespace {

using namespace marblebot;
using namespace marblebot::sim;

// The built-in scene: a 16 m × 12 m hall with an inner wall (door at 0.3 < y < 3), a
// pillar, and five marbles: A in front, B behind A and partly hidden by it, C behind the
// inner wall, D seen through the door, E beside the robot (lidar only); beams through the door
// find no wall within range_max and read +infinity.
GridMap docGrid() {
  return testing::makeGrid(320, 240, 0.05, Vec2(-8, -6), [](double x, double y) {
    const bool outer = std::abs(x) > 7.9 || std::abs(y) > 5.9;
    const bool inner = x > 1.0 && x < 1.2 && (y < 0.3 || y > 3.0);
    const bool pillar = x > -2.0 && x < -1.4 && y > 1.5 && y < 2.1;
    return outer || inner || pillar;
  });
}

std::vector<SceneMarble> docMarbles() {
  return {{0, Vec2(-3.0, -0.5), 0.5},
          {1, Vec2(-1.0, 0.4), 0.5},
          {2, Vec2(3.0, -2.0), 0.5},
          {3, Vec2(2.3, 2.96), 0.5},
          {4, Vec2(-6.0, -3.0), 0.5}};
}

cv::Mat toBgr(const RgbImage& image) {
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

// Top view: walls dark, marbles blue with their section at beam height outlined, each
// beam a line to its reading (red dot), beams without a return faint grey to range_max.
cv::Mat drawScan(const Scene& scene, const Pose2D& robot, const LidarConfig& config,
                 const std::vector<float>& ranges, double px_per_m) {
  const GridMap& g = *scene.walls;
  const int scale = std::max(1, static_cast<int>(std::lround(px_per_m * g.resolution())));
  cv::Mat pic(g.height() * scale, g.width() * scale, CV_8UC3, cv::Scalar(255, 255, 255));
  for (int row = 0; row < g.height(); ++row) {
    for (int col = 0; col < g.width(); ++col) {
      if (g.at(Pixel{col, row}) == Cell::kOccupied) {
        cv::rectangle(pic, cv::Rect(col * scale, row * scale, scale, scale), cv::Scalar(60, 60, 60),
                      cv::FILLED);
      }
    }
  }
  const double s = scale / g.resolution();
  auto at = [&](const Vec2& p) {
    return cv::Point(
        static_cast<int>(std::lround((p.x() - g.origin().x()) * s)),
        static_cast<int>(std::lround(g.height() * scale - (p.y() - g.origin().y()) * s)));
  };
  for (const SceneMarble& m : scene.marbles) {
    cv::circle(pic, at(m.position), static_cast<int>(m.radius * s), cv::Scalar(230, 160, 120),
               cv::FILLED, cv::LINE_AA);
    const double section =
        std::sqrt(std::max(0.0, m.radius * m.radius - std::pow(config.mount_height - m.radius, 2)));
    cv::circle(pic, at(m.position), static_cast<int>(section * s), cv::Scalar(204, 0, 0), 2,
               cv::LINE_AA);
  }
  const Pose2D sensor = compose(robot, Pose2D{config.mount_x, 0, 0});
  for (int i = 0; i < config.beams; ++i) {
    const double a = sensor.theta + config.angle_min + i * config.angleIncrement();
    const Vec2 d(std::cos(a), std::sin(a));
    if (std::isinf(ranges[i])) {
      cv::line(pic, at(sensor.position()), at(sensor.position() + config.range_max * d),
               cv::Scalar(215, 215, 215), 1, cv::LINE_AA);
      continue;
    }
    const Vec2 hit = sensor.position() + static_cast<double>(ranges[i]) * d;
    cv::line(pic, at(sensor.position()), at(hit), cv::Scalar(150, 150, 255), 1, cv::LINE_AA);
    cv::circle(pic, at(hit), 3, cv::Scalar(0, 0, 220), cv::FILLED, cv::LINE_AA);
  }
  // The robot: chassis outline and heading.
  const Vec2 c = robot.position(), f(std::cos(robot.theta), std::sin(robot.theta));
  const Vec2 l(-f.y(), f.x());
  std::vector<cv::Point> body = {at(c + 0.2225 * f + 0.1385 * l), at(c + 0.2225 * f - 0.1385 * l),
                                 at(c - 0.2225 * f - 0.1385 * l), at(c - 0.2225 * f + 0.1385 * l)};
  cv::polylines(pic, body, true, cv::Scalar(0, 140, 0), 2, cv::LINE_AA);
  cv::arrowedLine(pic, at(c), at(c + 0.6 * f), cv::Scalar(0, 140, 0), 2, cv::LINE_AA);
  // Only the part the lidar can reach (plus a metre), so big worlds stay readable.
  const int reach = static_cast<int>((config.range_max + 1.0) * s);
  const cv::Point centre = at(sensor.position());
  const cv::Rect window = cv::Rect(centre.x - reach, centre.y - reach, 2 * reach, 2 * reach) &
                          cv::Rect(0, 0, pic.cols, pic.rows);
  return pic(window).clone();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Render one camera frame and one lidar scan (PNG) of the built-in sensor scene or of a "
      "world file, with the default sensor parameters."};
  std::string out_dir = ".", world_path, name = "sim-sensors";
  std::vector<double> pose_values;
  unsigned seed = 1;
  app.add_option("--out-dir", out_dir, "folder for the pictures")->capture_default_str();
  app.add_option("--name", name, "pictures are NAME-camera.png and NAME-lidar.png")
      ->capture_default_str();
  app.add_option("--world", world_path,
                 "world YAML or floor-plan PNG instead of the built-in scene (marbles are "
                 "placed at random in free space)");
  app.add_option("--pose", pose_values,
                 "robot pose x y theta (default: built-in scene's pose, "
                 "or the world's start)")
      ->expected(3);
  app.add_option("--seed", seed, "lidar noise and marble placement seed")->capture_default_str();
  return runMain("marblebot-sim-sensors-pictures", app, argc, argv, [&] {
    std::optional<World> world;
    GridMap grid;
    Scene scene;
    Pose2D robot{-6.0, -1.0, 0.35};
    if (world_path.empty()) {
      grid = docGrid();
      scene = Scene{&grid, 2.0, docMarbles()};
    } else {
      world = loadWorld(world_path);
      scene = Scene{
          &world->grid, world->wall_height,
          testing::randomMarbles(world->grid, world->marbles.count, world->marbles.radius, seed)};
      robot = world->robot_start;
    }
    if (pose_values.size() == 3) robot = {pose_values[0], pose_values[1], pose_values[2]};

    const CameraConfig camera;
    RgbImage image;
    renderCamera(scene, robot, camera, &image);
    const std::string camera_png = out_dir + "/" + name + "-camera.png";
    if (!cv::imwrite(camera_png, toBgr(image)))
      throw std::runtime_error("cannot write " + camera_png);

    const LidarConfig lidar;
    std::mt19937_64 rng(seed);
    std::vector<float> ranges;
    castScan(scene, robot, lidar, &rng, &ranges);
    const std::string lidar_png = out_dir + "/" + name + "-lidar.png";
    if (!cv::imwrite(lidar_png, drawScan(scene, robot, lidar, ranges, 40.0))) {
      throw std::runtime_error("cannot write " + lidar_png);
    }
    int returns = 0;
    for (float r : ranges) returns += std::isfinite(r);
    std::cout << "wrote " << camera_png << " and " << lidar_png << " (" << returns << " of "
              << ranges.size() << " beams returned)\n";
    return kExitOk;
  });
}
