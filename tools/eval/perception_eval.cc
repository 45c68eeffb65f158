// marblebot-perception-eval: scores the perception pipeline that ships (its configuration
// perception/perception.yaml, the σ it estimates from each sweep) against ground truth, on
// sensor data rendered by the simulator's own sensor code (sim/lidar.h, sim/camera.h).
//
// For each seed and lidar noise σ: N random robot poses in free space, each with the
// world's marbles placed by the simulator's spawner plus four near the robot (two against
// a wall); overlapping camera pairs in scenes built for them; a scripted drive for the
// map. The counts of all seeds are pooled; the worst seed is printed beside each figure.
// Tune on seeds 1–5, report on held-out seeds (101–110 by default). The scoring rules
// are in perception_scoring.h (unit-tested).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <sstream>

#include "common/cli.h"
#include "common/input_error.h"
#include "common/progress.h"
#include "common/rng.h"
#include "common/world.h"
#include "perception/pipeline.h"
#include "tools/eval/perception_pictures.h"
#include "tools/eval/perception_scene.h"
#include "tools/eval/perception_scoring.h"

namespace {

using namespace marblebot;
using namespace marblebot::perception;
using namespace marblebot::perception::eval;

struct Options {
  std::string world = "worlds/bigworld.yaml";
  std::string config = "perception/perception.yaml";
  int poses = 300;
  std::string seeds = "101-110";
  std::vector<double> noises{0.01, 0.03};
  std::string out_dir = "build/perception-eval";
  bool json = false;
  bool diagnose = false;  // why each miss and false positive happened (stderr)
  int drive_steps = 900;
  int fusion_steps = 300;  // ticks of the drive that scores fusion
  // Which parts to score (a subset saves time when tuning one detector): lines, lidar,
  // camera, pairs, map, fusion.
  std::set<std::string> parts{"lines", "lidar", "camera", "pairs", "map", "fusion"};
  bool scores(const std::string& part) const { return parts.count(part) > 0; }
};

// Counts of one seed at one σ; seeds add up.
struct Counts {
  std::map<std::string, LineCounts> lines;  // per algorithm
  long lidar_visible = 0, lidar_found = 0, lidar_wall_visible = 0, lidar_wall_found = 0;
  long lidar_glimpses = 0, lidar_glimpses_found = 0;
  long lidar_detections = 0, lidar_false = 0, lidar_corner = 0;
  std::vector<double> lidar_error;  // m, matched visible marbles
  long cam_visible = 0, cam_found = 0, cam_glimpses = 0, cam_glimpses_found = 0;
  long cam_detections = 0, cam_false = 0;
  std::vector<double> cam_range_error;  // |D − D_true| / D_true, matched visible marbles
  long pairs = 0, pairs_separated = 0;
  long map_inter = 0, map_union = 0, map_free_inter = 0, map_free_union = 0;
  std::vector<double> sigma_estimate;    // m, per sweep
  long axes_sweeps = 0, axes_found = 0;  // the building's axes, per sweep
  std::vector<double> axes_error;  // rad, against the world's grid axes, modulo a quarter turn
  long fusion_confirmed = 0, fusion_confirmed_real = 0;    // tracks, judged once each
  long fusion_candidates = 0, fusion_candidates_real = 0;  // lidar-only, published unconfirmed
  long fusion_seen = 0, fusion_seen_found = 0, fusion_seen_confirmed = 0;
  long fusion_lidar_only = 0, fusion_lidar_only_found = 0;  // seen by the lidar, never the camera

  Counts& operator+=(const Counts& o) {
    for (const auto& [name, c] : o.lines) lines[name] += c;
    for (auto [a, b] : {std::pair{&lidar_visible, o.lidar_visible},
                        {&lidar_found, o.lidar_found},
                        {&lidar_wall_visible, o.lidar_wall_visible},
                        {&lidar_wall_found, o.lidar_wall_found},
                        {&lidar_glimpses, o.lidar_glimpses},
                        {&lidar_glimpses_found, o.lidar_glimpses_found},
                        {&lidar_detections, o.lidar_detections},
                        {&lidar_false, o.lidar_false},
                        {&lidar_corner, o.lidar_corner},
                        {&cam_visible, o.cam_visible},
                        {&cam_found, o.cam_found},
                        {&cam_glimpses, o.cam_glimpses},
                        {&cam_glimpses_found, o.cam_glimpses_found},
                        {&cam_detections, o.cam_detections},
                        {&cam_false, o.cam_false},
                        {&pairs, o.pairs},
                        {&pairs_separated, o.pairs_separated},
                        {&map_inter, o.map_inter},
                        {&map_union, o.map_union},
                        {&map_free_inter, o.map_free_inter},
                        {&map_free_union, o.map_free_union},
                        {&fusion_confirmed, o.fusion_confirmed},
                        {&fusion_confirmed_real, o.fusion_confirmed_real},
                        {&fusion_candidates, o.fusion_candidates},
                        {&fusion_candidates_real, o.fusion_candidates_real},
                        {&fusion_seen, o.fusion_seen},
                        {&fusion_seen_found, o.fusion_seen_found},
                        {&fusion_seen_confirmed, o.fusion_seen_confirmed},
                        {&fusion_lidar_only, o.fusion_lidar_only},
                        {&fusion_lidar_only_found, o.fusion_lidar_only_found},
                        {&axes_sweeps, o.axes_sweeps},
                        {&axes_found, o.axes_found}})
      *a += b;
    for (auto [a, b] : {std::pair{&lidar_error, &o.lidar_error},
                        {&cam_range_error, &o.cam_range_error},
                        {&sigma_estimate, &o.sigma_estimate},
                        {&axes_error, &o.axes_error}})
      a->insert(a->end(), b->begin(), b->end());
    return *this;
  }
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

// Lines of both algorithms on the marble-free segments the node uses, with the σ the node
// estimated for this sweep.
void scoreLinesAt(const WallTruth& truth, const Pipeline& pipeline, const PoseData& data,
                  const Pose2D& pose, const ScanResult& result, double noise,
                  std::uint64_t noise_seed, bool diagnose, Counts* counts) {
  std::vector<bool> on_marble(data.scan.ranges.size(), false);
  for (const auto& m : result.marbles)
    for (int b = m.first_beam; b <= m.last_beam; ++b) on_marble[static_cast<std::size_t>(b)] = true;
  std::vector<ScanPoint> wall_points;
  for (const ScanPoint& p : scanPoints(data.scan, pose))
    if (!on_marble[static_cast<std::size_t>(p.beam)]) wall_points.push_back(p);
  const auto segments =
      splitSegments(wall_points, data.scan.angle_increment, pipeline.config().segments);
  const Pose2D to_robot = inverse(pose);
  std::vector<WallView> walls;
  std::vector<Line> ideal;  // the bound: each wall's own points, fitted alone
  std::mt19937_64 ideal_rng(streamSeed(noise_seed, 17));
  for (const auto& [wall, hits] : data.hits.wall_hits) {
    std::vector<Vec2> robot_hits;
    for (const Vec2& h : hits) robot_hits.push_back(toParent(to_robot, h));
    walls.push_back(wallView(
        transformLine(truth.walls()[static_cast<std::size_t>(wall)].line, to_robot), robot_hits));
    if (robot_hits.size() >= 2)
      ideal.push_back(idealWallFit(robot_hits, data.scan.mount, noise, ideal_rng));
  }
  counts->lines["ideal_fit"] += scoreLines(ideal, walls);
  for (LineAlgorithm algorithm : {LineAlgorithm::kIncremental, LineAlgorithm::kSplitAndMerge}) {
    const auto lines = pipeline.extractLines(segments, algorithm, result.noise_sigma);
    const LineCounts c = scoreLines(lines, walls);
    counts->lines[algorithmName(algorithm)] += c;
    if (diagnose && c.false_lines > 0)
      std::cerr << algorithmName(algorithm) << ": " << c.false_lines << " false line(s) at pose "
                << pose.x << " " << pose.y << " " << pose.theta << "\n";
  }
}

// For a false detection: the beams of its arc and three either side, each with its range,
// its distance from the fitted circle, and where its ray would enter the circle.
void printBeamsAround(const Scan& scan, const LidarMarble& m, const LidarMarbleConfig& config) {
  const double section = config.sectionRadius();
  const Vec2 oc = m.robot - scan.mount;
  for (int b = std::max(0, m.first_beam - 3);
       b <= std::min<int>(int(scan.ranges.size()) - 1, m.last_beam + 3); ++b) {
    const double angle = scan.angle_min + scan.angle_increment * b;
    const Vec2 ray(std::cos(angle), std::sin(angle));
    const double r = scan.ranges[std::size_t(b)];
    const double along = oc.dot(ray),
                 perp = std::sqrt(std::max(0.0, oc.squaredNorm() - along * along));
    const double entry = perp < section ? along - std::sqrt(section * section - perp * perp) : NAN;
    const Vec2 p = scan.mount + r * ray;
    std::cerr << "   beam " << b << (b >= m.first_beam && b <= m.last_beam ? " *" : "  ")
              << " range " << r << " resid " << (p - m.robot).norm() - section << " perp " << perp
              << " entry " << entry << "\n";
  }
}

// For a false detection: the 3 m square of the world around its centre, one character per
// cell ('#' wall, '.' free), the scan's points ('o', '*' on the arc), the centre ('C').
void printNeighbourhood(const World& world, const Scan& scan, const Pose2D& pose,
                        const LidarMarble& m, double clearance) {
  const double res = world.grid.resolution();
  const int half = int(std::lround(1.5 / res));
  std::vector<std::string> rows(std::size_t(2 * half + 1),
                                std::string(std::size_t(2 * half + 1), ' '));
  auto cell = [&](const Vec2& p, int* cx, int* cy) {
    *cx = int(std::floor((p.x() - m.world.x()) / res + 0.5)) + half;
    *cy = half - int(std::floor((p.y() - m.world.y()) / res + 0.5));
    return *cx >= 0 && *cy >= 0 && *cx <= 2 * half && *cy <= 2 * half;
  };
  for (int y = 0; y <= 2 * half; ++y)
    for (int x = 0; x <= 2 * half; ++x) {
      const Vec2 p = m.world + Vec2((x - half) * res, (half - y) * res);
      rows[std::size_t(y)][std::size_t(x)] = world.grid.isFree(p) ? '.' : '#';
    }
  for (const ScanPoint& p : scanPoints(scan, pose)) {
    int x = 0, y = 0;
    if (cell(p.world, &x, &y))
      rows[std::size_t(y)][std::size_t(x)] =
          p.beam >= m.first_beam && p.beam <= m.last_beam ? '*' : 'o';
  }
  int x = 0, y = 0;
  if (cell(m.world, &x, &y)) rows[std::size_t(y)][std::size_t(x)] = 'C';
  const Vec2 to_robot = (pose.position() - m.world).normalized();
  std::cerr << "   centre clearance " << clearance << ", robot towards " << to_robot.x() << " "
            << to_robot.y() << "\n";
  for (const auto& r : rows) std::cerr << "   |" << r << "|\n";
}

void scoreLidarAt(const World& world, const FreeSpace& free,
                  const std::vector<sim::SceneMarble>& marbles, const PoseData& data,
                  const Pose2D& pose, const ScanResult& result, const std::vector<Vec2>& corners,
                  const LidarMarbleConfig& config, bool diagnose, Counts* counts) {
  std::vector<Vec2> truths, detections;
  for (const auto& m : marbles) truths.push_back(m.position);
  for (const auto& d : result.marbles) detections.push_back(d.world);
  const Matching match =
      matchOneToOne(truths, detections, std::vector<double>(truths.size(), kLidarGate));
  for (std::size_t t = 0; t < marbles.size(); ++t) {
    const auto& m = marbles[t];
    const auto beams = data.hits.marble_beams.find(m.id);
    const int n = beams == data.hits.marble_beams.end() ? 0 : beams->second;
    const Visibility v = lidarVisibility(n, (m.position - pose.position()).norm());
    const bool found = match.truth_to_detection[t] >= 0;
    if (v == Visibility::kGlimpse) {
      ++counts->lidar_glimpses;
      counts->lidar_glimpses_found += found;
    }
    if (v != Visibility::kVisible) continue;
    const bool at_wall = free.clearance(m.position) < free.wallBand(m.radius).hi + 0.01;
    ++counts->lidar_visible;
    counts->lidar_wall_visible += at_wall;
    if (found) {
      ++counts->lidar_found;
      counts->lidar_wall_found += at_wall;
      counts->lidar_error.push_back((detections[match.truth_to_detection[t]] - m.position).norm());
    } else if (diagnose) {
      std::vector<Vec2> arc;
      for (const ScanPoint& p : scanPoints(data.scan, pose))
        if (std::abs((p.world - m.position).norm() - 0.49) < 0.1) arc.push_back(p.robot);
      const Vec2 rb = toParent(inverse(pose), m.position);
      LidarMarbleConfig used = config;  // the σ the detector used for this sweep
      used.noise_sigma = result.noise_sigma;
      used.building_axis = result.building_axis;
      std::cerr << "lidar miss at " << rb.x() << " " << rb.y() << ": range "
                << (m.position - pose.position()).norm() << " beams " << n << " at_wall " << at_wall
                << " points " << arc.size() << ": " << explainArc(arc, data.scan.mount, used)
                << "\n";
      LidarMarble truth;
      truth.world = m.position;
      truth.first_beam = truth.last_beam = -1;
      if (at_wall) printNeighbourhood(world, data.scan, pose, truth, free.clearance(m.position));
    }
  }
  for (std::size_t d = 0; d < result.marbles.size(); ++d) {
    ++counts->lidar_detections;
    if (match.detection_to_truth[d] >= 0) continue;
    ++counts->lidar_false;
    const double corner = nearestCornerDistance(detections[d], corners);
    counts->lidar_corner += corner < kCornerRadius;
    if (diagnose) {
      const auto& m = result.marbles[d];
      std::cerr << "lidar FP at " << m.robot.x() << " " << m.robot.y() << ": range " << m.range
                << " n " << m.npoints << " rms " << m.rms << " radius " << m.section_radius
                << " corner " << corner << " sigma " << result.noise_sigma << " beams "
                << m.first_beam << "-" << m.last_beam << "\n";
      printBeamsAround(data.scan, m, config);
      printNeighbourhood(world, data.scan, pose, m, free.clearance(m.world));
    }
  }
  (void)world;
}

void scoreCameraAt(const std::vector<sim::SceneMarble>& marbles, const PoseData& data,
                   const Pose2D& pose, const std::vector<CameraMarble>& found,
                   const sim::CameraConfig& camera, bool diagnose, Counts* counts) {
  const Vec2 cam = toParent(pose, Vec2(camera.mount_x, 0.0));
  std::vector<Vec2> truths, detections;
  std::vector<double> gates, distances;
  for (const auto& m : marbles) {
    truths.push_back(m.position);
    distances.push_back(std::hypot((m.position - cam).norm(), m.radius - camera.mount_height));
    gates.push_back(cameraGate(m.radius, distances.back()));
  }
  for (const auto& d : found) detections.push_back(d.world);
  const Matching match = matchOneToOne(truths, detections, gates);
  for (std::size_t t = 0; t < marbles.size(); ++t) {
    const auto px = data.marble_pixels.find(marbles[t].id);
    const int pixels = px == data.marble_pixels.end() ? 0 : px->second;
    const Visibility v = cameraVisibility(pixels, distances[t]);
    const int d = match.truth_to_detection[t];
    if (v == Visibility::kGlimpse) {
      ++counts->cam_glimpses;
      counts->cam_glimpses_found += d >= 0;
    }
    if (v != Visibility::kVisible) continue;
    ++counts->cam_visible;
    if (d >= 0) {
      ++counts->cam_found;
      counts->cam_range_error.push_back(std::abs(found[d].distance - distances[t]) / distances[t]);
    } else if (diagnose) {
      double nearest = INFINITY, nearest_distance = NAN;
      for (const auto& f : found)
        if ((f.world - marbles[t].position).norm() < nearest)
          nearest = (f.world - marbles[t].position).norm(), nearest_distance = f.distance;
      std::cerr << "camera miss: dist " << distances[t] << " pixels " << pixels
                << " nearest detection " << nearest << " m away, at distance " << nearest_distance
                << "\n";
    }
  }
  for (std::size_t d = 0; d < found.size(); ++d) {
    ++counts->cam_detections;
    counts->cam_false += match.detection_to_truth[d] < 0;
    if (diagnose && match.detection_to_truth[d] < 0)
      std::cerr << "camera FP: distance " << found[d].distance << " inliers " << found[d].inliers
                << "\n";
  }
}

// Overlapping pairs: a near marble in front of a far one, overlapping in the image;
// separated = both matched, one-to-one (two distinct detections).
void scorePairs(const World& world, const FreeSpace& free, const PipelineConfig& config,
                std::mt19937_64& rng, int n, Counts* counts, const std::string& picture) {
  sim::CameraConfig camera;
  auto u = [](std::mt19937_64& r) { return uniform01(r); };  // common/rng.h: same draws everywhere
  CameraMarbleDetector detector(config.camera);
  int drawn = 0;
  for (int k = 0, tries = 0; k < n && tries < 50 * n; ++tries) {
    const auto start = free.sample(rng, 0.5, 1e9);
    if (!start) break;
    const Pose2D pose{start->x(), start->y(), 2 * M_PI * u(rng)};
    const double d1 = 2.0 + 5.0 * u(rng), d2 = d1 + 1.2 + 2.5 * u(rng);
    const double b1 = (u(rng) - 0.5) * 0.6;
    const double beta1 = std::asin(0.5 / d1), beta2 = std::asin(0.5 / d2);
    // Angular offset between 30 % and 90 % of the sum of the angular radii: they overlap.
    // Two statements: the operands of * are unsequenced, so one expression drawing twice
    // would give compilers the choice of order.
    const double spread = 0.3 + 0.6 * u(rng);
    const double side = u(rng) < 0.5 ? -1 : 1;
    const double off = spread * (beta1 + beta2) * side;
    const Vec2 cam = toParent(pose, Vec2(camera.mount_x, 0));
    auto at = [&](double d, double b) -> Vec2 {
      const double h = std::sqrt(d * d - 0.15 * 0.15);
      return cam + h * Vec2(std::cos(pose.theta + b), std::sin(pose.theta + b));
    };
    const Vec2 p1 = at(d1, b1), p2 = at(d2, b1 + off);
    if (free.clearance(p1) < 0.51 || free.clearance(p2) < 0.51) continue;
    const std::vector<sim::SceneMarble> marbles{{0, p1, 0.5}, {1, p2, 0.5}};
    sim::RgbImage image;
    sim::CameraTruth truth;
    sim::renderCamera(sceneOf(world, marbles), pose, camera, &image, &truth);
    int px[2] = {0, 0};
    for (int id : truth.marble_id)
      if (id >= 0) px[id]++;
    if (px[0] < kCameraVisiblePixels || px[1] < kCameraVisiblePixels) continue;  // a wall hides one
    ++k;
    const auto found = detector.detect(toFrame(camera, image), pose);
    std::vector<Vec2> detections;
    for (const auto& d : found) detections.push_back(d.world);
    const Matching match =
        matchOneToOne({p1, p2}, detections, {cameraGate(0.5, d1), cameraGate(0.5, d2)});
    counts->pairs++;
    counts->pairs_separated += match.matched() == 2;
    if (!picture.empty() && drawn < 2)
      drawCameraPicture(image, found, picture + std::to_string(drawn++) + ".png");
  }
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
  const sim::Scene scene = sceneOf(world, {});
  sim::LidarConfig lidar;
  lidar.noise_sigma = noise;
  Pose2D pose = world.robot_start;
  auto u = [](std::mt19937_64& r) { return uniform01(r); };  // common/rng.h: same draws everywhere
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
      counts->map_inter += pred_occ && truth_occ;
      counts->map_union += pred_occ || truth_occ;
      counts->map_free_inter += !pred_occ && !truth_occ;
      counts->map_free_union += !pred_occ || !truth_occ;
      img.at<cv::Vec3b>(image_row, col) =
          pred_occ ? (truth_occ ? cv::Vec3b(0, 0, 0) : cv::Vec3b(0, 0, 255))
                   : (truth_occ ? cv::Vec3b(255, 0, 255) : cv::Vec3b(254, 254, 254));
    }
  if (!picture.empty()) cv::imwrite(picture, img);
}

// Fusion over a drive: which places MARBLES would send the mission to. A scripted drive
// (straight steps of 0.1 m, turning towards open space, never into a marble) among the
// world's marbles from a random pose; per tick the frame, then the scan (the node's
// order). Each published track is judged once as a candidate and once when confirmed: real
// when a true marble lies within kFusionGate of it then. A marble is *seen* when the lidar
// (≥ 5 beams within 8 m) or the camera (≥ 20 px within 10 m) had it in view on ≥ 2 ticks;
// found when a published track lay within the gate of it on some tick.
constexpr double kFusionGate = 0.5;  // m, the marble radius

void scoreFusion(const World& world, const FreeSpace& free, const WallTruth& walls,
                 const PipelineConfig& config, double noise, std::mt19937_64& rng, int steps,
                 std::uint64_t noise_seed, bool diagnose, Counts* counts) {
  auto u = [](std::mt19937_64& r) { return uniform01(r); };  // common/rng.h: same draws everywhere
  const auto start = free.sample(rng, 0.6, 1e9);
  if (!start) return;
  Pose2D pose{start->x(), start->y(), wrapAngle(2 * M_PI * u(rng))};
  const auto marbles = placeMarbles(world, free, rng, pose, 4);
  const sim::Scene scene = sceneOf(world, marbles);
  sim::LidarConfig lidar;
  lidar.noise_sigma = noise;
  const sim::CameraConfig camera;
  Pipeline pipeline(config);
  std::map<int, int> lidar_ticks, camera_ticks;  // marble id → ticks in view
  std::set<int> found_any, found_confirmed, judged_candidate, judged_confirmed;
  auto nearest = [&](const Vec2& p) {
    int best = -1;
    double best_d = kFusionGate;
    for (const auto& m : marbles)
      if ((m.position - p).norm() < best_d) best = m.id, best_d = (m.position - p).norm();
    return best;
  };
  auto blocked = [&](const Vec2& p) {
    if (free.clearance(p) <= 0.35) return true;
    for (const auto& m : marbles)
      if ((m.position - p).norm() < m.radius + 0.45) return true;
    return false;
  };
  for (int step = 0; step < steps; ++step) {
    const PoseData data = renderPose(world, walls, marbles, pose, lidar, camera,
                                     noise_seed * 7919 + static_cast<std::uint64_t>(step), true);
    pipeline.processFrame(step, toFrame(camera, data.image), pose);
    pipeline.processScan(step, data.scan, pose);
    const Vec2 cam = toParent(pose, Vec2(camera.mount_x, 0.0));
    for (const auto& m : marbles) {
      const auto beams = data.hits.marble_beams.find(m.id);
      const int n = beams == data.hits.marble_beams.end() ? 0 : beams->second;
      if (lidarVisibility(n, (m.position - pose.position()).norm()) == Visibility::kVisible)
        ++lidar_ticks[m.id];
      const auto px = data.marble_pixels.find(m.id);
      const double dist = std::hypot((m.position - cam).norm(), m.radius - camera.mount_height);
      if (cameraVisibility(px == data.marble_pixels.end() ? 0 : px->second, dist) ==
          Visibility::kVisible)
        ++camera_ticks[m.id];
    }
    for (const MarbleTrack& t : pipeline.fusion().published()) {
      const int truth = nearest(t.position);
      const bool confirmed = pipeline.fusion().status(t) == TrackStatus::kConfirmed;
      if (truth >= 0) (confirmed ? found_confirmed : found_any).insert(truth);
      if (truth >= 0 && confirmed) found_any.insert(truth);
      if (!confirmed && judged_candidate.insert(t.id).second) {
        ++counts->fusion_candidates;
        counts->fusion_candidates_real += truth >= 0;
      }
      if (confirmed && judged_confirmed.insert(t.id).second) {
        ++counts->fusion_confirmed;
        counts->fusion_confirmed_real += truth >= 0;
        if (diagnose && truth < 0) {
          double gap = INFINITY;
          for (const auto& m : marbles) gap = std::min(gap, (m.position - t.position).norm());
          std::cerr << "fusion: false confirmed track " << t.id << " at " << t.position.x() << " "
                    << t.position.y() << ": " << (t.position - pose.position()).norm()
                    << " m from the robot, lidar " << t.lidar_hits << " camera " << t.camera_hits
                    << ", nearest marble " << gap << " m\n";
        }
      }
    }
    // The next pose: ahead, or towards the most open direction when the way closes.
    auto open = [&](double heading) {
      return sim::castRay(scene, pose.position(), Vec2(std::cos(heading), std::sin(heading)), 0.4,
                          10.0);
    };
    if (open(pose.theta) < 1.2 || u(rng) < 0.02) {
      double best = pose.theta, best_open = 0;
      for (int k = 0; k < 24; ++k) {
        const double h = pose.theta + (k - 12) * M_PI / 12 + 0.1 * u(rng);
        const double o = open(h) * (0.6 + 0.4 * u(rng));
        if (o > best_open) best = h, best_open = o;
      }
      pose.theta = wrapAngle(best);
    }
    const Vec2 next = pose.position() + 0.1 * Vec2(std::cos(pose.theta), std::sin(pose.theta));
    if (blocked(next))
      pose.theta = wrapAngle(pose.theta + M_PI / 2);
    else
      pose.x = next.x(), pose.y = next.y();
  }
  for (const auto& m : marbles) {
    const bool by_lidar = lidar_ticks[m.id] >= 2, by_camera = camera_ticks[m.id] >= 2;
    if (!by_lidar && !by_camera) continue;
    ++counts->fusion_seen;
    counts->fusion_seen_found += found_any.count(m.id) > 0;
    counts->fusion_seen_confirmed += found_confirmed.count(m.id) > 0;
    if (by_lidar && camera_ticks[m.id] == 0) {
      ++counts->fusion_lidar_only;
      counts->fusion_lidar_only_found += found_any.count(m.id) > 0;
    }
  }
}

// One seed at one σ.
Counts runSeed(const World& world, const FreeSpace& free, const WallTruth& walls,
               const std::vector<Vec2>& corners, const PipelineConfig& config, const Options& o,
               std::uint64_t seed, double noise, bool pictures) {
  Counts counts;
  std::mt19937_64 rng(seed);
  auto u = [](std::mt19937_64& r) { return uniform01(r); };  // common/rng.h: same draws everywhere
  sim::LidarConfig lidar;
  lidar.noise_sigma = noise;
  const sim::CameraConfig camera;
  const std::string sigma_mm = std::to_string(int(std::lround(noise * 1000))) + "mm";
  for (int i = 0; i < o.poses; ++i) {
    auto p = free.sample(rng, 0.4, 1e9);
    if (!p) throw std::runtime_error("no free space in the world");
    const Pose2D pose{p->x(), p->y(), wrapAngle(2 * M_PI * u(rng))};
    const auto marbles = placeMarbles(world, free, rng, pose, 4);
    const PoseData data = renderPose(world, walls, marbles, pose, lidar, camera, seed * 1000003 + i,
                                     o.scores("camera"));
    Pipeline pipeline(config);  // fresh: each pose is scored alone
    const ScanResult result = pipeline.processScan(0, data.scan, pose);
    counts.sigma_estimate.push_back(result.noise_sigma);
    // A world image's walls run along its grid: the axes found (robot frame) against those.
    ++counts.axes_sweeps;
    if (result.building_axis) {
      ++counts.axes_found;
      const double world_angle =
          std::atan2(result.building_axis->y(), result.building_axis->x()) + pose.theta;
      counts.axes_error.push_back(std::abs(std::remainder(world_angle, M_PI / 2)));
    }
    if (o.scores("lines"))
      scoreLinesAt(walls, pipeline, data, pose, result, noise, seed * 1000003 + i, o.diagnose,
                   &counts);
    if (o.scores("lidar"))
      scoreLidarAt(world, free, marbles, data, pose, result, corners, config.lidar, o.diagnose,
                   &counts);
    std::vector<CameraMarble> found;
    if (o.scores("camera")) {
      found = pipeline.processFrame(0, toFrame(camera, data.image), pose);
      scoreCameraAt(marbles, data, pose, found, camera, o.diagnose, &counts);
    }
    if (pictures && i < 3 && o.scores("camera")) {
      const std::string stem = o.out_dir + "/example" + std::to_string(i) + "_" + sigma_mm;
      drawScanPicture(world, pose, data.scan, result.lines, result.marbles, marbles,
                      stem + "_scan.png");
      drawCameraPicture(data.image, found, stem + "_camera.png");
    }
  }
  std::mt19937_64 pair_rng(seed + 7);
  if (o.scores("pairs"))
    scorePairs(world, free, config, pair_rng, std::max(50, o.poses / 2), &counts,
               pictures ? o.out_dir + "/pair" : "");
  std::mt19937_64 drive_rng(seed + 11);
  if (o.scores("map"))
    scoreMap(world, free, config, noise, drive_rng, o.drive_steps, &counts,
             pictures ? o.out_dir + "/map_sigma" + sigma_mm + ".png" : "");
  std::mt19937_64 fusion_rng(seed + 13);
  if (o.scores("fusion"))
    scoreFusion(world, free, walls, config, noise, fusion_rng, o.fusion_steps, seed, o.diagnose,
                &counts);
  return counts;
}

enum class Better { kHigher, kLower, kNone };
struct Metric {
  std::string name;
  double value;
  const char* unit;  // count, m or ratio
  Better better;
};

std::vector<Metric> metrics(const Counts& c, double noise) {
  std::vector<Metric> rows;
  for (const std::string name : {"incremental", "split_and_merge"}) {
    const LineCounts l = c.lines.count(name) ? c.lines.at(name) : LineCounts{};
    rows.push_back(
        {"lines " + name + " TP rate", ratio(l.found, l.visible), "ratio", Better::kHigher});
    rows.push_back({"lines " + name + " FP rate", ratio(l.false_lines, l.detections), "ratio",
                    Better::kLower});
    rows.push_back({"lines " + name + " walls >= 1 m found", ratio(l.long_found, l.long_visible),
                    "ratio", Better::kHigher});
  }
  // The bound under the same gate: a TLS fit to each wall's own points (idealWallFit).
  const LineCounts ideal = c.lines.count("ideal_fit") ? c.lines.at("ideal_fit") : LineCounts{};
  rows.push_back({"lines bound (ideal split) TP rate", ratio(ideal.found, ideal.visible), "ratio",
                  Better::kNone});
  rows.push_back({"lines bound (ideal split) walls >= 1 m found",
                  ratio(ideal.long_found, ideal.long_visible), "ratio", Better::kNone});
  rows.push_back({"lidar sigma true", noise, "m", Better::kNone});
  rows.push_back(
      {"lidar sigma estimate median", quantile(c.sigma_estimate, 0.5), "m", Better::kNone});
  rows.push_back(
      {"lidar sigma estimate 5 %", quantile(c.sigma_estimate, 0.05), "m", Better::kNone});
  rows.push_back(
      {"lidar sigma estimate 95 %", quantile(c.sigma_estimate, 0.95), "m", Better::kNone});
  rows.push_back(
      {"building axes found", ratio(c.axes_found, c.axes_sweeps), "ratio", Better::kHigher});
  rows.push_back({"building axes error median", quantile(c.axes_error, 0.5), "rad", Better::kNone});
  rows.push_back({"building axes error 95 %", quantile(c.axes_error, 0.95), "rad", Better::kNone});
  rows.push_back({"lidar marbles visible", double(c.lidar_visible), "count", Better::kNone});
  rows.push_back({"lidar recall", ratio(c.lidar_found, c.lidar_visible), "ratio", Better::kHigher});
  rows.push_back({"lidar recall at walls", ratio(c.lidar_wall_found, c.lidar_wall_visible), "ratio",
                  Better::kHigher});
  rows.push_back({"lidar detections", double(c.lidar_detections), "count", Better::kNone});
  rows.push_back({"lidar precision", 1.0 - ratio(c.lidar_false, c.lidar_detections), "ratio",
                  Better::kHigher});
  rows.push_back({"lidar corner detections", double(c.lidar_corner), "count", Better::kLower});
  rows.push_back(
      {"lidar median position error", quantile(c.lidar_error, 0.5), "m", Better::kLower});
  rows.push_back({"lidar glimpses (1-4 beams)", double(c.lidar_glimpses), "count", Better::kNone});
  rows.push_back({"lidar glimpses found", ratio(c.lidar_glimpses_found, c.lidar_glimpses), "ratio",
                  Better::kNone});
  rows.push_back({"camera marbles visible", double(c.cam_visible), "count", Better::kNone});
  rows.push_back({"camera recall", ratio(c.cam_found, c.cam_visible), "ratio", Better::kHigher});
  rows.push_back({"camera detections", double(c.cam_detections), "count", Better::kNone});
  rows.push_back(
      {"camera precision", 1.0 - ratio(c.cam_false, c.cam_detections), "ratio", Better::kHigher});
  rows.push_back(
      {"camera median range error", quantile(c.cam_range_error, 0.5), "ratio", Better::kLower});
  rows.push_back(
      {"camera 95 % range error", quantile(c.cam_range_error, 0.95), "ratio", Better::kLower});
  rows.push_back({"camera glimpses (< 20 px)", double(c.cam_glimpses), "count", Better::kNone});
  rows.push_back({"camera glimpses found", ratio(c.cam_glimpses_found, c.cam_glimpses), "ratio",
                  Better::kNone});
  rows.push_back({"camera pairs", double(c.pairs), "count", Better::kNone});
  rows.push_back(
      {"camera pairs separated", ratio(c.pairs_separated, c.pairs), "ratio", Better::kHigher});
  rows.push_back(
      {"map IoU occupied (visited)", ratio(c.map_inter, c.map_union), "ratio", Better::kHigher});
  rows.push_back({"map IoU free (visited)", ratio(c.map_free_inter, c.map_free_union), "ratio",
                  Better::kHigher});
  rows.push_back({"fusion marbles seen (drive)", double(c.fusion_seen), "count", Better::kNone});
  rows.push_back({"fusion recall (published)", ratio(c.fusion_seen_found, c.fusion_seen), "ratio",
                  Better::kHigher});
  rows.push_back({"fusion recall (confirmed)", ratio(c.fusion_seen_confirmed, c.fusion_seen),
                  "ratio", Better::kHigher});
  rows.push_back(
      {"fusion lidar-only marbles seen", double(c.fusion_lidar_only), "count", Better::kNone});
  rows.push_back({"fusion lidar-only recall (published)",
                  ratio(c.fusion_lidar_only_found, c.fusion_lidar_only), "ratio", Better::kHigher});
  rows.push_back({"fusion confirmed tracks", double(c.fusion_confirmed), "count", Better::kNone});
  rows.push_back({"fusion confirmed precision", ratio(c.fusion_confirmed_real, c.fusion_confirmed),
                  "ratio", Better::kHigher});
  rows.push_back({"fusion candidate tracks", double(c.fusion_candidates), "count", Better::kNone});
  rows.push_back({"fusion candidate precision",
                  ratio(c.fusion_candidates_real, c.fusion_candidates), "ratio", Better::kNone});
  return rows;
}

// "101-110" or "1,2,5" (or a mix: "1-3,7").
std::vector<std::uint64_t> parseSeeds(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) {
    const auto dash = part.find('-');
    try {
      const std::uint64_t lo = std::stoull(part.substr(0, dash));
      const std::uint64_t hi = dash == std::string::npos ? lo : std::stoull(part.substr(dash + 1));
      if (hi < lo || hi - lo > 1000) throw std::invalid_argument("range");
      for (std::uint64_t s = lo; s <= hi; ++s) seeds.push_back(s);
    } catch (const std::exception&) {
      throw InputError("--seeds", part, "expected N, N-M or a comma-separated list of them");
    }
  }
  if (seeds.empty()) throw InputError("--seeds", text, "no seed");
  return seeds;
}

struct Column {
  double noise;
  std::vector<Metric> pooled;
  std::vector<double> worst;
  std::vector<std::uint64_t> worst_seed;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "marblebot-perception-eval: scores the shipped perception pipeline (lines, lidar marbles, "
      "camera marbles, occupancy map) on sensor data rendered by the simulator's sensor code, "
      "pooled over seeds, at several lidar noise levels. Prints a table (pooled | worst seed), "
      "writes <out>/perception_eval.csv and PNG examples."};
  Options o;
  app.add_option("--world", o.world, "world YAML")->check(CLI::ExistingFile);
  app.add_option("--config", o.config, "perception YAML: the shipped one by default")
      ->check(CLI::ExistingFile);
  app.add_option("--poses", o.poses, "random robot poses per seed and noise level");
  app.add_option("--seeds", o.seeds, "seeds, e.g. 101-110 (held out) or 1-5 (tuning)");
  app.add_option("--noise", o.noises, "true lidar noise sigmas, m")->delimiter(',');
  app.add_option("--out", o.out_dir, "output folder for CSV and PNGs");
  app.add_option("--drive-steps", o.drive_steps, "scans of the scripted drive for the map");
  app.add_option("--parts", o.parts,
                 "parts to score, comma-separated (default all): lines, lidar, camera, pairs, map, "
                 "fusion")
      ->delimiter(',')
      ->check(CLI::IsMember({"lines", "lidar", "camera", "pairs", "map", "fusion"}));
  app.add_option("--fusion-steps", o.fusion_steps, "ticks of the drive that scores fusion");
  app.add_flag("--json", o.json, "print one JSON object per metric (with its unit)");
  app.add_flag("--diagnose", o.diagnose,
               "log every missed marble / false detection / false line to stderr");
  return runMain("marblebot-perception-eval", app, argc, argv, [&] {
    const std::vector<std::uint64_t> seeds = parseSeeds(o.seeds);
    const World world = loadWorld(o.world);
    const FreeSpace free(world);
    const WallTruth walls(world.grid);
    const std::vector<Vec2> corners = wallCorners(world.grid);
    // The detectors never see the true σ: the shipped configuration, as the node loads it.
    const PipelineConfig config = loadPipelineConfig(o.config);
    std::filesystem::create_directories(o.out_dir);
    std::ofstream csv(o.out_dir + "/perception_eval.csv");
    csv << "noise_sigma,seed,metric,value,unit\n";
    std::cout << "world " << world.name << ", config " << o.config << ", " << o.poses
              << " poses per seed, seeds " << o.seeds << " (pooled | worst seed)\n";
    std::vector<Column> columns;
    Progress progress =
        Progress::onStderr("perception-eval", long(o.noises.size() * seeds.size()), "seed runs");
    for (double noise : o.noises) {
      Counts pooled;
      Column col{noise, {}, {}, {}};
      std::vector<std::vector<Metric>> per_seed;
      for (std::uint64_t seed : seeds) {
        const bool pictures = seed == seeds.front();
        const Counts c = runSeed(world, free, walls, corners, config, o, seed, noise, pictures);
        per_seed.push_back(metrics(c, noise));
        for (const Metric& m : per_seed.back())
          csv << noise << ',' << seed << ',' << m.name << ',' << m.value << ',' << m.unit << '\n';
        pooled += c;
        progress.step();
      }
      col.pooled = metrics(pooled, noise);
      for (std::size_t r = 0; r < col.pooled.size(); ++r) {
        double worst = per_seed[0][r].value;
        std::uint64_t at = seeds[0];
        for (std::size_t s = 1; s < seeds.size(); ++s) {
          const double v = per_seed[s][r].value;
          const bool worse = col.pooled[r].better == Better::kHigher ? v < worst : v > worst;
          if (col.pooled[r].better != Better::kNone && worse) worst = v, at = seeds[s];
        }
        col.worst.push_back(col.pooled[r].better == Better::kNone ? NAN : worst);
        col.worst_seed.push_back(at);
        const Metric& m = col.pooled[r];
        csv << noise << ",pooled," << m.name << ',' << m.value << ',' << m.unit << '\n';
        if (o.json) {
          nlohmann::json j{{"metric", m.name},     {"value", m.value}, {"unit", m.unit},
                           {"noise_sigma", noise}, {"seeds", o.seeds}, {"poses", o.poses}};
          if (m.better != Better::kNone) j["worst_seed"] = {{"seed", at}, {"value", worst}};
          std::cout << j.dump() << '\n';
        }
      }
      columns.push_back(std::move(col));
    }
    progress.finish();
    std::cout << std::left << std::setw(46) << "metric" << std::setw(7) << "unit";
    for (const Column& c : columns)
      std::cout << std::setw(24) << ("sigma=" + std::to_string(c.noise).substr(0, 4));
    std::cout << "\n";
    for (std::size_t r = 0; r < columns.front().pooled.size(); ++r) {
      std::cout << std::left << std::setw(46) << columns.front().pooled[r].name << std::setw(7)
                << columns.front().pooled[r].unit;
      for (const Column& c : columns) {
        std::ostringstream cell;
        cell << std::setprecision(4) << c.pooled[r].value;
        if (!std::isnan(c.worst[r])) cell << " | " << c.worst[r] << " (" << c.worst_seed[r] << ")";
        std::cout << std::setw(24) << cell.str();
      }
      std::cout << "\n";
    }
    csv.close();  // complete on disk before the chart reads it
    drawScoresChart(o.out_dir + "/perception_eval.csv", o.noises,
                    o.out_dir + "/perception_eval.png");
    std::cout << "CSV and pictures in " << o.out_dir << "\n";
    return kExitOk;
  });
}
