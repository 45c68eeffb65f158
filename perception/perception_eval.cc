// marblebot-perception-eval: scores perception against ground truth on sensor data
// rendered by the simulator's own sensor code (sim/lidar.h, sim/camera.h).
//
// For each lidar noise σ, the same N random robot poses in free space are drawn; each pose
// gets the world's marbles placed in free space (weighted by the world's spawn weights, not
// touching walls or each other) plus a few placed near the robot, some against a wall, so
// every pose has something to find. Scores: lines against the wall lines the noise-free
// scan hits, lidar marbles (within 8 m) and camera marbles (visible, within 10 m) against
// the placed marbles, separation of overlapping camera pairs (scenes built for it), and
// the map IoU after a scripted drive. Prints a table, writes CSV and PNG examples.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <set>

#include "common/clearance.h"
#include "common/cli.h"
#include "common/world.h"
#include "perception/eval_truth.h"
#include "perception/pipeline.h"
#include "sim/camera.h"
#include "sim/lidar.h"
#include "sim/marble_spawn.h"

namespace {

using namespace marblebot;
using namespace marblebot::perception;

constexpr double kDeg = M_PI / 180.0;
bool g_diagnose = false;  // --diagnose: why each miss and false positive happened (stderr)
std::string g_out_dir;

struct Options {
  std::string world = "worlds/bigworld.yaml";
  int poses = 300;
  std::uint64_t seed = 1;
  std::vector<double> noises{0.0, 0.01, 0.03};
  std::string out_dir = "build/perception-eval";
  std::string config;
  bool json = false;
  int drive_steps = 900;
};

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// Free-space sampling on the world grid, with the clearance (m) a point needs.
class FreeSpace {
 public:
  explicit FreeSpace(const World& world) : world_(world), clearance_(clearanceMetres(world.grid)) {
    for (int row = 0; row < world.grid.height(); ++row)
      for (int col = 0; col < world.grid.width(); ++col)
        if (world.grid.at(Pixel{col, row}) == Cell::kFree) cells_.push_back({col, row});
  }
  double clearance(const Vec2& p) const { return clearanceAt(clearance_, world_.grid, p); }
  // A uniform point of free space with clearance in [lo, hi] (tries a bounded number of times).
  std::optional<Vec2> sample(std::mt19937_64& rng, double lo, double hi, const Vec2* near = nullptr,
                             double near_radius = 0.0) const {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int attempt = 0; attempt < 20000; ++attempt) {
      Vec2 p = Vec2::Zero();
      if (near) {
        const double r = near_radius * std::sqrt(u(rng)), a = 2 * M_PI * u(rng);
        p = *near + r * Vec2(std::cos(a), std::sin(a));
      } else {
        const Pixel c = cells_[static_cast<std::size_t>(u(rng) * cells_.size()) % cells_.size()];
        p = world_.grid.pixelCentre(c) +
            world_.grid.resolution() * Vec2(u(rng) - 0.5, u(rng) - 0.5);
      }
      if (!world_.grid.isFree(p)) continue;
      const double c = clearance(p);
      if (c >= lo && c <= hi) return p;
    }
    return std::nullopt;
  }

 private:
  const World& world_;
  cv::Mat clearance_;
  std::vector<Pixel> cells_;
};

// The world's marbles, placed by the simulator's own spawner (free space, spawn weights
// per room, not touching walls nor each other), kept clear of this pose instead of the
// world's start; then `extra_near` more within 8 m of the robot for statistics.
std::vector<sim::SceneMarble> placeMarbles(const World& world, const FreeSpace& free,
                                           std::mt19937_64& rng, const Pose2D& robot,
                                           int extra_near) {
  const double r = world.marbles.radius;
  World posed = world;
  posed.robot_start = robot;
  sim::SpawnRules rules;
  rules.count = world.marbles.count;
  rules.radius = r;
  std::vector<sim::SceneMarble> marbles = sim::spawnMarbles(posed, rules, rng());
  auto fits = [&](const Vec2& p) {
    if ((p - robot.position()).norm() < r + rules.start_keepout) return false;
    for (const auto& m : marbles)
      if ((m.position - p).norm() < 2 * r + rules.margin) return false;
    return true;
  };
  // Near the robot, within 8 m: half in the open, half against a wall.
  const Vec2 centre = robot.position();
  for (int k = 0, tries = 0; k < extra_near && tries < 200; ++tries) {
    const bool at_wall = k % 2 == 1;
    auto p =
        free.sample(rng, at_wall ? r + 1e-3 : r + 0.05, at_wall ? r + 0.02 : 1e9, &centre, 8.0);
    if (p && fits(*p)) {
      marbles.push_back({static_cast<int>(marbles.size()), *p, r});
      ++k;
    }
  }
  return marbles;
}

struct Counts {
  // lines, per algorithm
  std::map<std::string, long> line_tp, line_visible, line_det, line_fp;
  // lidar marbles
  long lidar_visible = 0, lidar_found = 0, lidar_det = 0, lidar_det_ok = 0, lidar_corner_fp = 0;
  long lidar_wall_visible = 0, lidar_wall_found = 0, lidar_glimpsed = 0, lidar_glimpsed_found = 0;
  std::vector<double> lidar_err;
  // camera marbles
  long cam_visible = 0, cam_found = 0, cam_det = 0, cam_det_ok = 0;
  std::map<int, std::pair<long, long>> cam_band;  // band → (visible, found)
  std::vector<double> cam_range_err;
  long pairs = 0, pairs_separated = 0;
  double map_iou = NAN, map_free_iou = NAN;
};

// Noise-free hits per wall line, and which beams hit marbles.
struct ScanTruth {
  std::map<WallLine, std::vector<Vec2>> wall_hits;
  std::map<int, int> marble_beams;  // marble id → beams that hit it
};

ScanTruth scanTruth(const sim::Scene& scene, const Pose2D& pose, const sim::LidarConfig& lidar) {
  ScanTruth t;
  sim::LidarConfig exact = lidar;
  exact.noise_sigma = 0.0;
  std::vector<float> ranges;
  sim::castScan(scene, pose, exact, nullptr, &ranges);
  const Vec2 sensor = toParent(pose, Vec2(lidar.mount_x, 0.0));
  const double section = std::sqrt(0.25 - std::pow(lidar.mount_height - 0.5, 2));
  for (int i = 0; i < static_cast<int>(ranges.size()); ++i) {
    if (!std::isfinite(ranges[i])) continue;
    const double a = pose.theta + lidar.angle_min + lidar.angleIncrement() * i;
    const Vec2 hit = sensor + double(ranges[i]) * Vec2(std::cos(a), std::sin(a));
    bool on_marble = false;
    for (const auto& m : scene.marbles) {
      if (std::abs((hit - m.position).norm() - section) < 0.01) {
        t.marble_beams[m.id]++;
        on_marble = true;
      }
    }
    if (on_marble) continue;
    if (auto w = wallLineOfHit(*scene.walls, hit, 1e-3)) t.wall_hits[*w].push_back(hit);
  }
  return t;
}

sim::Scene sceneOf(const World& world, const std::vector<sim::SceneMarble>& marbles) {
  sim::Scene s;
  s.walls = &world.grid;
  s.wall_height = world.wall_height;
  s.marbles = marbles;
  return s;
}

CameraFrame toFrame(const sim::CameraConfig& c, const sim::RgbImage& image) {
  CameraFrame f;
  f.width = image.width;
  f.height = image.height;
  f.row_stride = 3 * image.width;
  f.fx = c.fx();
  f.fy = c.fy();
  f.cx = c.cx();
  f.cy = c.cy();
  f.mount_x = c.mount_x;
  f.mount_height = c.mount_height;
  f.rgb = image.rgb.data();
  return f;
}

// Picture of one pose: the map around the robot, scan points, lines, marbles.
void drawScanPicture(const World& world, const Pose2D& pose, const perception::Scan& scan,
                     const std::vector<Line>& lines, const std::vector<LidarMarble>& found,
                     const std::vector<sim::SceneMarble>& truth, const std::string& path) {
  const double scale = 40.0, half = 10.0;  // px per m, half-width in m
  const int size = static_cast<int>(2 * half * scale);
  cv::Mat img(size, size, CV_8UC3, cv::Scalar(255, 255, 255));
  auto px = [&](const Vec2& w) {
    const Vec2 d = w - pose.position();
    return cv::Point(int(size / 2 + d.x() * scale), int(size / 2 - d.y() * scale));
  };
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const Vec2 w = pose.position() + Vec2((x - size / 2) / scale, (size / 2 - y) / scale);
      if (!world.grid.isFree(w)) img.at<cv::Vec3b>(y, x) = cv::Vec3b(170, 170, 170);
    }
  for (const auto& m : truth) cv::circle(img, px(m.position), int(0.49 * scale), {0, 160, 0}, 2);
  for (const ScanPoint& p : scanPoints(scan, pose)) cv::circle(img, px(p.world), 2, {0, 0, 0}, -1);
  for (const Line& l : lines) {
    const Line w = transformLine(l, pose);
    cv::line(img, px(w.p0), px(w.p1), {255, 80, 0}, 2);
  }
  for (const auto& m : found) cv::circle(img, px(m.world), int(0.49 * scale), {0, 0, 255}, 2);
  cv::circle(img, px(pose.position()), 6, {0, 0, 0}, -1);
  cv::line(img, px(pose.position()), px(toParent(pose, Vec2(0.6, 0))), {0, 0, 0}, 2);
  cv::putText(img, "grey walls, black scan, blue lines, green truth, red lidar marbles", {8, 20},
              cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1);
  cv::imwrite(path, img);
}

void drawCameraPicture(const sim::RgbImage& image, const std::vector<CameraMarble>& found,
                       const std::string& path) {
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  cv::resize(bgr, bgr, {}, 2.0, 2.0, cv::INTER_NEAREST);
  for (const auto& m : found) {
    cv::circle(bgr, cv::Point(int(2 * m.u), int(2 * m.v)), int(2 * m.radius_px), {0, 255, 255}, 2);
    std::ostringstream label;
    label << std::fixed << std::setprecision(2) << m.distance << " m";
    cv::putText(bgr, label.str(), cv::Point(int(2 * m.u) - 20, int(2 * (m.v - m.radius_px)) - 4),
                cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 255, 255}, 1);
  }
  cv::imwrite(path, bgr);
}

// Scores one pose into `counts`.
void scorePose(const World& world, const FreeSpace& free, const PipelineConfig& config,
               const Pose2D& pose, const std::vector<sim::SceneMarble>& marbles, double noise,
               std::uint64_t noise_seed, const std::vector<Vec2>& corners, Counts* counts,
               const std::string& picture_stem) {
  const sim::Scene scene = sceneOf(world, marbles);
  sim::LidarConfig lidar;
  lidar.noise_sigma = noise;
  std::mt19937_64 noise_rng(noise_seed);
  std::vector<float> ranges;
  sim::castScan(scene, pose, lidar, &noise_rng, &ranges);
  const perception::Scan scan = sim::makeLaserScan(lidar, ranges);
  const ScanTruth truth = scanTruth(scene, pose, lidar);

  Pipeline pipeline(config);
  const ScanResult result = pipeline.processScan(0, scan, pose);

  // Lines, for both algorithms on the same (marble-free) segments the node uses.
  std::vector<ScanPoint> wall_points;
  {
    std::vector<bool> on_marble(scan.ranges.size(), false);
    for (const auto& m : result.marbles)
      for (int b = m.first_beam; b <= m.last_beam; ++b) on_marble[b] = true;
    for (const ScanPoint& p : scanPoints(scan, pose))
      if (!on_marble[p.beam]) wall_points.push_back(p);
  }
  const auto segments = splitSegments(wall_points, scan.angle_increment, config.segments);
  std::vector<Line> sm_lines;
  for (LineAlgorithm algorithm : {LineAlgorithm::kIncremental, LineAlgorithm::kSplitAndMerge}) {
    const std::string name = algorithmName(algorithm);
    const auto lines = pipeline.extractLines(segments, algorithm);
    if (algorithm == LineAlgorithm::kSplitAndMerge) sm_lines = lines;
    std::set<WallLine> matched;
    // Compared in the robot frame, where the line was measured: in the world frame an
    // angle error would be amplified into r by the distance from the world origin.
    const Pose2D to_robot = inverse(pose);
    for (const Line& l : lines) {
      const Line w = transformLine(l, pose);
      bool any = false;
      for (const auto& [wall, hits] : truth.wall_hits) {
        const Line wall_robot = transformLine(wallLineNormalForm(world.grid, wall), to_robot);
        if (matchesWall(l, wall_robot, 0.05, 2 * kDeg)) {
          any = true;
          matched.insert(wall);
        }
      }
      counts->line_det[name]++;
      if (!any) counts->line_fp[name]++;
      if (!any && g_diagnose) {
        double best_dr = 1e9, best_da = 1e9;
        for (const auto& [wall, hits] : truth.wall_hits) {
          const Line g = transformLine(wallLineNormalForm(world.grid, wall), to_robot);
          if (std::abs(angleDiff(l.alpha, g.alpha)) < 0.1 &&
              std::abs(l.r - g.r) < std::abs(best_dr))
            best_dr = l.r - g.r, best_da = angleDiff(l.alpha, g.alpha);
        }
        std::cerr << name << " FP r " << w.r << " a " << w.alpha << " n " << l.npoints << " len "
                  << l.length() << " rms " << l.rms << " range " << (0.5 * (l.p0 + l.p1)).norm()
                  << " best dr " << best_dr << " da " << best_da / kDeg << "\n";
      }
    }
    for (const auto& [wall, hits] : truth.wall_hits) {
      // Visible: at least 6 beams and 0.5 m of the wall line seen.
      double span = 0;
      for (const Vec2& h : hits) span = std::max(span, (h - hits.front()).norm());
      if (hits.size() < 6 || span < 0.5) continue;
      counts->line_visible[name]++;
      if (matched.count(wall)) counts->line_tp[name]++;
    }
  }

  // Lidar marbles: visible = ≥ 3 noise-free beams on it, centre within 8 m of the robot.
  const double gate = 0.3;
  for (const auto& m : marbles) {
    const auto it = truth.marble_beams.find(m.id);
    if (it == truth.marble_beams.end() || it->second < 3) continue;
    if ((m.position - pose.position()).norm() > 8.0) continue;
    const bool at_wall = free.clearance(m.position) < m.radius + 0.03;
    // Visible: at least 5 noise-free beams on it (the detector's minimum); marbles showing
    // only 3 or 4 beams are counted separately.
    const double best_any = [&] {
      double b = 1e9;
      for (const auto& d : result.marbles) b = std::min(b, (d.world - m.position).norm());
      return b;
    }();
    counts->lidar_glimpsed++;
    counts->lidar_glimpsed_found += best_any < gate;
    if (it->second < 5) continue;
    counts->lidar_visible++;
    counts->lidar_wall_visible += at_wall;
    double best = 1e9;
    for (const auto& d : result.marbles) best = std::min(best, (d.world - m.position).norm());
    if (best >= gate && g_diagnose) {
      // The noisy points on this marble, and why the detector refused them.
      std::vector<Vec2> arc;
      for (const ScanPoint& p : scanPoints(scan, pose))
        if (std::abs((p.world - m.position).norm() - 0.49) < 0.1) arc.push_back(p.robot);
      std::cerr << "lidar miss: range " << (m.position - pose.position()).norm() << " beams "
                << it->second << " at_wall " << at_wall << " nearest det " << best << " points "
                << arc.size() << ": " << explainArc(arc, scan.mount, config.lidar) << "\n";
    }
    if (best < gate) {
      counts->lidar_found++;
      counts->lidar_wall_found += at_wall;
      counts->lidar_err.push_back(best);
    }
  }
  for (const auto& d : result.marbles) {
    counts->lidar_det++;
    double best = 1e9;
    for (const auto& m : marbles) best = std::min(best, (d.world - m.position).norm());
    if (best < gate) {
      counts->lidar_det_ok++;
    } else {
      double corner = 1e9;
      for (const Vec2& c : corners) corner = std::min(corner, (c - d.world).norm());
      if (corner < 1.0) counts->lidar_corner_fp++;
      if (g_diagnose)
        std::cerr << "lidar FP: range " << d.range << " n " << d.npoints << " rms " << d.rms
                  << " radius " << d.section_radius << " corner " << corner << " nearest marble "
                  << best << "\n";
    }
  }

  // Camera marbles: visible = ≥ 20 pixels of it in the frame, centre within 10 m of camera.
  sim::CameraConfig camera;
  sim::RgbImage image;
  sim::CameraTruth camera_truth;
  sim::renderCamera(scene, pose, camera, &image, &camera_truth);
  const auto found = pipeline.processFrame(0, toFrame(camera, image), pose);
  std::map<int, int> pixels;
  for (int id : camera_truth.marble_id)
    if (id >= 0) pixels[id]++;
  const Vec2 cam = toParent(pose, Vec2(camera.mount_x, 0.0));
  for (const auto& m : marbles) {
    const double dist = std::hypot((m.position - cam).norm(), m.radius - camera.mount_height);
    if (pixels[m.id] < 20 || dist > 10.0) continue;
    counts->cam_visible++;
    const int band = std::min(4, static_cast<int>(dist / 2.0));
    counts->cam_band[band].first++;
    const double g = std::max(0.5, 0.15 * dist);
    const CameraMarble* best = nullptr;
    for (const auto& d : found)
      if ((d.world - m.position).norm() < g &&
          (!best || (d.world - m.position).norm() < (best->world - m.position).norm()))
        best = &d;
    if (!best && g_diagnose) {
      std::cerr << "camera miss: dist " << dist << " pixels " << pixels[m.id] << " found "
                << found.size() << "\n";
      static int k = 0;
      drawCameraPicture(image, found, g_out_dir + "/camera_miss" + std::to_string(k++) + ".png");
    }
    if (best) {
      counts->cam_found++;
      counts->cam_band[band].second++;
      counts->cam_range_err.push_back(std::abs(best->distance - dist) / dist);
    }
  }
  for (const auto& d : found) {
    counts->cam_det++;
    bool ok = false;
    for (const auto& m : marbles) {
      const double dist = std::hypot((m.position - cam).norm(), m.radius - camera.mount_height);
      ok |= (d.world - m.position).norm() < std::max(0.5, 0.15 * dist);
    }
    counts->cam_det_ok += ok;
  }
  if (!picture_stem.empty()) {
    drawScanPicture(world, pose, scan, sm_lines, result.marbles, marbles,
                    picture_stem + "_scan.png");
    drawCameraPicture(image, found, picture_stem + "_camera.png");
  }
}

// Overlapping pairs: a near marble in front of a far one, overlapping in the image.
void scorePairs(const World& world, const FreeSpace& free, const PipelineConfig& config,
                std::mt19937_64& rng, int n, Counts* counts, const std::string& picture) {
  sim::CameraConfig camera;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  CameraMarbleDetector detector(config.camera);
  int drawn = 0, rejected_clearance = 0, rejected_hidden = 0;
  for (int k = 0, tries = 0; k < n && tries < 50 * n; ++tries) {
    const auto start = free.sample(rng, 0.5, 1e9);
    if (!start) break;
    Pose2D pose;
    pose.x = (*start)(0);
    pose.y = (*start)(1);
    pose.theta = 2 * M_PI * u(rng);
    const double d1 = 2.0 + 5.0 * u(rng), d2 = d1 + 1.2 + 2.5 * u(rng);
    const double b1 = (u(rng) - 0.5) * 0.6;
    const double beta1 = std::asin(0.5 / d1), beta2 = std::asin(0.5 / d2);
    // Angular offset between 30 % and 90 % of the sum of the angular radii: they overlap.
    const double off = (0.3 + 0.6 * u(rng)) * (beta1 + beta2) * (u(rng) < 0.5 ? -1 : 1);
    const Vec2 cam = toParent(pose, Vec2(camera.mount_x, 0));
    auto at = [&](double d, double b) -> Vec2 {  // a Vec2, not a dangling expression
      const double h = std::sqrt(d * d - 0.15 * 0.15);
      return cam + h * Vec2(std::cos(pose.theta + b), std::sin(pose.theta + b));
    };
    const Vec2 p1 = at(d1, b1), p2 = at(d2, b1 + off);
    if (free.clearance(p1) < 0.51 || free.clearance(p2) < 0.51) {
      ++rejected_clearance;
      continue;
    }
    std::vector<sim::SceneMarble> marbles(2);
    marbles[0].id = 0;
    marbles[0].position = p1;
    marbles[1].id = 1;
    marbles[1].position = p2;
    const sim::Scene scene = sceneOf(world, marbles);
    sim::RgbImage image;
    sim::CameraTruth truth;
    sim::renderCamera(scene, pose, camera, &image, &truth);
    int px[2] = {0, 0};
    for (int id : truth.marble_id)
      if (id >= 0) px[id]++;
    if (px[0] < 20 || px[1] < 20) {  // a wall hides one of them
      ++rejected_hidden;
      continue;
    }
    ++k;
    const auto found = detector.detect(toFrame(camera, image), pose);
    int matched = 0;
    for (const auto& m : marbles) {
      const double dist = std::hypot((m.position - cam).norm(), 0.15);
      for (const auto& d : found)
        if ((d.world - m.position).norm() < std::max(0.5, 0.15 * dist)) {
          ++matched;
          break;
        }
    }
    counts->pairs++;
    counts->pairs_separated += matched == 2 && found.size() == 2;
    if (!picture.empty() && drawn < 2)
      drawCameraPicture(image, found, picture + std::to_string(drawn++) + ".png");
  }
  if (g_diagnose)
    std::cerr << "pairs: " << counts->pairs << " rejected clearance " << rejected_clearance
              << " hidden " << rejected_hidden << "\n";
}

// A scripted drive: straight steps of 0.1 m (1 m/s at 10 Hz), turning towards the most open
// direction when the way ahead closes; the scans build a map scored against the world.
void scoreMap(const World& world, const FreeSpace& free, PipelineConfig config, double noise,
              std::mt19937_64& rng, int steps, Counts* counts, const std::string& picture) {
  config.map.resolution = world.grid.resolution();
  config.map.origin = world.grid.origin();
  config.map.width = world.grid.width();
  config.map.height = world.grid.height();
  Pipeline pipeline(config);
  const std::vector<sim::SceneMarble> none;
  const sim::Scene scene = sceneOf(world, none);
  sim::LidarConfig lidar;
  lidar.noise_sigma = noise;
  Pose2D pose = world.robot_start;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto open = [&](const Pose2D& p, double heading) {
    return sim::castRay(scene, p.position(), Vec2(std::cos(heading), std::sin(heading)), 0.4, 10.0);
  };
  for (int step = 0; step < steps; ++step) {
    std::vector<float> ranges;
    sim::castScan(scene, pose, lidar, &rng, &ranges);
    pipeline.processScan(step, sim::makeLaserScan(lidar, ranges), pose);
    if (open(pose, pose.theta) < 1.0 || u(rng) < 0.01) {
      double best = pose.theta, best_open = 0;
      for (int k = 0; k < 24; ++k) {
        const double h = pose.theta + (k - 12) * M_PI / 12 + 0.1 * u(rng);
        const double o = open(pose, h) * (0.6 + 0.4 * u(rng));
        if (o > best_open) best = h, best_open = o;
      }
      pose.theta = wrapAngle(best);
    }
    Pose2D next = pose;
    next.x += 0.1 * std::cos(pose.theta);
    next.y += 0.1 * std::sin(pose.theta);
    if (free.clearance(next.position()) > 0.35)
      pose = next;
    else
      pose.theta = wrapAngle(pose.theta + M_PI / 2);
  }
  const OccupancyMap& map = pipeline.map();
  long inter = 0, uni = 0, free_inter = 0, free_uni = 0;
  cv::Mat img(map.height(), map.width(), CV_8UC3, cv::Scalar(205, 205, 205));
  // The visited area: the cells the map knows, plus the wall cells bordering known free
  // cells (a wall surface the map should have marked but left unknown is a miss).
  auto known_free = [&](int col, int row) {
    return col >= 0 && row >= 0 && col < map.width() && row < map.height() &&
           map.classify(col, row) == 0;
  };
  for (int row = 0; row < map.height(); ++row)
    for (int col = 0; col < map.width(); ++col) {
      const int c = map.classify(col, row);
      const int image_row = map.height() - 1 - row;
      const bool truth_occ = world.grid.at(Pixel{col, image_row}) != Cell::kFree;
      const bool borders = known_free(col - 1, row) || known_free(col + 1, row) ||
                           known_free(col, row - 1) || known_free(col, row + 1);
      if (c < 0 && !(truth_occ && borders)) continue;
      const bool pred_occ = c == 1;
      inter += pred_occ && truth_occ;
      uni += pred_occ || truth_occ;
      free_inter += !pred_occ && !truth_occ;
      free_uni += !pred_occ || !truth_occ;
      img.at<cv::Vec3b>(image_row, col) =
          pred_occ ? (truth_occ ? cv::Vec3b(0, 0, 0) : cv::Vec3b(0, 0, 255))
                   : (truth_occ ? cv::Vec3b(255, 0, 255) : cv::Vec3b(254, 254, 254));
    }
  counts->map_iou = uni ? double(inter) / uni : NAN;
  counts->map_free_iou = free_uni ? double(free_inter) / free_uni : NAN;
  if (!picture.empty()) cv::imwrite(picture, img);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "marblebot-perception-eval: scores lines, lidar marbles, camera marbles and the occupancy "
      "map on sensor data rendered by the simulator's sensor code, at several lidar noise "
      "levels. Prints a table, writes <out>/perception_eval.csv and PNG examples."};
  Options o;
  app.add_option("--world", o.world, "world YAML")->check(CLI::ExistingFile);
  app.add_option("--poses", o.poses, "random robot poses per noise level");
  app.add_option("--seed", o.seed, "random seed (poses, marbles, noise)");
  app.add_option("--noise", o.noises, "lidar noise sigmas, m")->delimiter(',');
  app.add_option("--out", o.out_dir, "output folder for CSV and PNGs");
  app.add_option("--config", o.config, "perception YAML (as marblebot-perception --config)")
      ->check(CLI::ExistingFile);
  app.add_option("--drive-steps", o.drive_steps, "scans of the scripted drive for the map");
  app.add_flag("--json", o.json, "print one JSON object per metric");
  app.add_flag("--diagnose", g_diagnose,
               "log every missed marble / false detection / false line with its reason to stderr, "
               "and save camera misses as PNGs");
  return runMain("marblebot-perception-eval", app, argc, argv, [&] {
    g_out_dir = o.out_dir;
    const World world = loadWorld(o.world);
    const FreeSpace free(world);
    const std::vector<Vec2> corners = wallCorners(world.grid);
    std::filesystem::create_directories(o.out_dir);
    std::ofstream csv(o.out_dir + "/perception_eval.csv");
    csv << "noise_sigma,metric,value\n";
    std::cout << "world " << world.name << ", " << o.poses << " poses per noise level, seed "
              << o.seed << "\n";
    std::cout << std::left << std::setw(34) << "metric";
    for (double s : o.noises)
      std::cout << std::setw(12) << ("sigma=" + std::to_string(s).substr(0, 4));
    std::cout << "\n";
    std::vector<std::vector<std::pair<std::string, double>>> table;
    for (double noise : o.noises) {
      PipelineConfig config = o.config.empty() ? PipelineConfig{} : loadPipelineConfig(o.config);
      config.lines.noise_sigma = config.lidar.noise_sigma = std::max(noise, 0.005);
      Counts counts;
      std::mt19937_64 rng(o.seed);
      std::uniform_real_distribution<double> u(0.0, 1.0);
      for (int i = 0; i < o.poses; ++i) {
        auto p = free.sample(rng, 0.4, 1e9);
        if (!p) throw std::runtime_error("no free space in the world");
        const Pose2D pose{p->x(), p->y(), wrapAngle(2 * M_PI * u(rng))};
        const auto marbles = placeMarbles(world, free, rng, pose, 4);
        const std::string stem =
            i < 3 && noise == o.noises[std::min<std::size_t>(1, o.noises.size() - 1)]
                ? o.out_dir + "/example" + std::to_string(i)
                : "";
        scorePose(world, free, config, pose, marbles, noise, o.seed * 1000003 + i, corners, &counts,
                  stem);
      }
      std::mt19937_64 pair_rng(o.seed + 7);
      scorePairs(world, free, config, pair_rng, std::max(50, o.poses / 2), &counts,
                 noise == o.noises.front() ? o.out_dir + "/pair" : "");
      std::mt19937_64 drive_rng(o.seed + 11);
      scoreMap(
          world, free, config, noise, drive_rng, o.drive_steps, &counts,
          o.out_dir + "/map_sigma" + std::to_string(int(std::lround(noise * 1000))) + "mm.png");

      std::vector<std::pair<std::string, double>> rows;
      for (const std::string name : {"incremental", "split_and_merge"}) {
        rows.push_back({"lines " + name + " TP rate",
                        double(counts.line_tp[name]) / std::max(1L, counts.line_visible[name])});
        rows.push_back({"lines " + name + " FP rate",
                        double(counts.line_fp[name]) / std::max(1L, counts.line_det[name])});
      }
      rows.push_back({"lidar marbles visible (<=8 m)", double(counts.lidar_visible)});
      rows.push_back({"lidar recall incl. 3-4 beam glimpses",
                      double(counts.lidar_glimpsed_found) / std::max(1L, counts.lidar_glimpsed)});
      rows.push_back(
          {"lidar recall", double(counts.lidar_found) / std::max(1L, counts.lidar_visible)});
      rows.push_back({"lidar recall at walls",
                      double(counts.lidar_wall_found) / std::max(1L, counts.lidar_wall_visible)});
      rows.push_back(
          {"lidar precision", double(counts.lidar_det_ok) / std::max(1L, counts.lidar_det)});
      rows.push_back({"lidar corner detections", double(counts.lidar_corner_fp)});
      rows.push_back({"lidar median position error m", median(counts.lidar_err)});
      rows.push_back({"camera marbles visible (<=10 m)", double(counts.cam_visible)});
      rows.push_back(
          {"camera recall", double(counts.cam_found) / std::max(1L, counts.cam_visible)});
      rows.push_back(
          {"camera precision", double(counts.cam_det_ok) / std::max(1L, counts.cam_det)});
      rows.push_back({"camera median range error", median(counts.cam_range_err)});
      for (int band = 0; band < 5; ++band) {
        const auto [vis, fnd] = counts.cam_band[band];
        rows.push_back({"camera recall " + std::to_string(2 * band) + "-" +
                            std::to_string(2 * band + 2) + " m",
                        vis ? double(fnd) / vis : NAN});
      }
      rows.push_back(
          {"camera pairs separated", double(counts.pairs_separated) / std::max(1L, counts.pairs)});
      rows.push_back({"camera pairs", double(counts.pairs)});
      rows.push_back({"map IoU occupied (visited)", counts.map_iou});
      rows.push_back({"map IoU free (visited)", counts.map_free_iou});
      for (const auto& [metric, value] : rows) {
        csv << noise << ',' << metric << ',' << value << '\n';
        if (o.json) {
          std::cout << nlohmann::json{{"metric", metric},
                                      {"value", value},
                                      {"unit", "ratio"},
                                      {"noise_sigma", noise}}
                           .dump()
                    << '\n';
        }
      }
      table.push_back(rows);
    }
    for (std::size_t r = 0; r < table.front().size(); ++r) {
      std::cout << std::left << std::setw(34) << table.front()[r].first;
      for (const auto& col : table)
        std::cout << std::setw(12) << std::setprecision(4) << col[r].second;
      std::cout << "\n";
    }
    std::cout << "CSV and pictures in " << o.out_dir << "\n";
    return kExitOk;
  });
}
