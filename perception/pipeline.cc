#include "perception/pipeline.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

#include "common/config_file.h"
#include "common/input_error.h"
#include "perception/building_axes.h"
#include "perception/incremental_lines.h"
#include "perception/split_and_merge.h"

namespace marblebot::perception {

const char* algorithmName(LineAlgorithm algorithm) {
  return algorithm == LineAlgorithm::kIncremental ? "incremental" : "split_and_merge";
}

std::optional<LineAlgorithm> parseAlgorithm(const std::string& name) {
  if (name == "incremental") return LineAlgorithm::kIncremental;
  if (name == "split_and_merge") return LineAlgorithm::kSplitAndMerge;
  return std::nullopt;
}

std::optional<InputProblem> checkScan(const Scan& scan, const PipelineConfig& config) {
  if (scan.ranges.empty()) return InputProblem{"empty", "ranges: empty"};
  if (static_cast<int>(scan.ranges.size()) != config.expected_beams) {
    return InputProblem{"beam_count", "ranges: " + std::to_string(scan.ranges.size()) +
                                          " beams, expected " +
                                          std::to_string(config.expected_beams)};
  }
  if (!std::isfinite(scan.angle_min) || !std::isfinite(scan.angle_increment) ||
      scan.angle_increment <= 0.0) {
    return InputProblem{"angles",
                        "angle_min/angle_increment: not a finite start and a "
                        "positive finite step"};
  }
  if (!(scan.range_max > scan.range_min) || !(scan.range_min >= 0.0) ||
      !std::isfinite(scan.range_max)) {
    return InputProblem{"range_limits", "range_min/range_max: not a finite interval >= 0"};
  }
  if (!std::isfinite(scan.mount.x()) || !std::isfinite(scan.mount.y()) ||
      !(scan.mount_height >= 0.0) || !std::isfinite(scan.mount_height)) {
    return InputProblem{"mount",
                        "mount_x/mount_y/mount_height: not a finite position above "
                        "the floor"};
  }
  // +inf is "no return" (an open view is legal); NaN or -inf everywhere is a broken sensor.
  const bool any_reading = std::any_of(scan.ranges.begin(), scan.ranges.end(),
                                       [](float r) { return std::isfinite(r) || r == INFINITY; });
  if (!any_reading) return InputProblem{"no_reading", "ranges: no valid reading (all NaN)"};
  return std::nullopt;
}

std::optional<InputProblem> checkFrame(const CameraFrame& frame, int pixel_format,
                                       std::size_t data_size, const PipelineConfig& config) {
  if (pixel_format != 1) {
    return InputProblem{"pixel_format",
                        "pixel_format: " + std::to_string(pixel_format) + ", expected RGB8"};
  }
  if (frame.width != config.expected_width || frame.height != config.expected_height) {
    return InputProblem{"size", "width/height: " + std::to_string(frame.width) + "x" +
                                    std::to_string(frame.height) + ", expected " +
                                    std::to_string(config.expected_width) + "x" +
                                    std::to_string(config.expected_height)};
  }
  if (frame.row_stride < 3 * frame.width) {
    return InputProblem{"row_stride", "row_stride: shorter than 3 * width"};
  }
  if (data_size < static_cast<std::size_t>(frame.row_stride) * frame.height) {
    return InputProblem{
        "data", "data: " + std::to_string(data_size) + " bytes, shorter than row_stride * height"};
  }
  if (!(frame.fx > 0.0) || !(frame.fy > 0.0) || !std::isfinite(frame.fx) ||
      !std::isfinite(frame.fy) || !std::isfinite(frame.cx) || !std::isfinite(frame.cy)) {
    return InputProblem{"intrinsics", "fx/fy/cx/cy: not valid intrinsics"};
  }
  if (!std::isfinite(frame.mount_x) || !std::isfinite(frame.mount_height)) {
    return InputProblem{"mount", "mount_x/mount_height: not finite"};
  }
  return std::nullopt;
}

Pipeline::Pipeline(PipelineConfig config)
    : config_(config), camera_(config.camera), fusion_(config.fusion), map_(config.map) {}

std::vector<Line> Pipeline::extractLines(const std::vector<Segment>& segments,
                                         LineAlgorithm algorithm, double noise_sigma) const {
  LineConfig lines = config_.lines;
  lines.noise_sigma = noise_sigma;
  return algorithm == LineAlgorithm::kIncremental ? incrementalLines(segments, lines)
                                                  : splitAndMerge(segments, lines);
}

ScanResult Pipeline::processScan(std::int64_t tick, const Scan& scan, const Pose2D& robot) {
  ScanResult result;
  const std::vector<ScanPoint> points = scanPoints(scan, robot);
  const std::vector<Segment> segments =
      splitSegments(points, scan.angle_increment, config_.segments);
  result.noise_sigma = sweepNoiseSigma(config_.noise, segments);  // from this sweep
  // The beam height is the sweep's own (laser_scan_t.mount_height): it sets the section
  // radius of a marble in the scan plane.
  LidarMarbleConfig lidar = config_.lidar;
  lidar.beam_height = scan.mount_height;
  lidar.noise_sigma = result.noise_sigma;
  // The building's axes from the sweep's wall lines, before marble arcs are taken out:
  // arcs are no lines, and walls are most of a sweep.
  result.building_axis = buildingAxis(
      extractLines(segments, LineAlgorithm::kSplitAndMerge, result.noise_sigma), config_.axes);
  lidar.building_axis = result.building_axis;
  lidar.sweep_beams = static_cast<int>(scan.ranges.size());
  result.marbles = detectLidarMarbles(segments, scan.mount, robot, lidar, noReturnAngles(scan));

  // Marble arcs are no walls: lines and the map leave their beams out.
  std::vector<bool> on_marble(scan.ranges.size(), false);
  for (const LidarMarble& m : result.marbles) {
    for (int b = m.first_beam; b <= m.last_beam; ++b) on_marble[static_cast<std::size_t>(b)] = true;
  }
  std::vector<ScanPoint> wall_points;
  for (const ScanPoint& p : points) {
    if (!on_marble[static_cast<std::size_t>(p.beam)]) wall_points.push_back(p);
  }
  const auto wall_segments = splitSegments(wall_points, scan.angle_increment, config_.segments);
  result.lines = extractLines(wall_segments, config_.line_algorithm, result.noise_sigma);

  std::vector<MarbleDetection> detections;
  for (const LidarMarble& m : result.marbles) {
    detections.push_back({m.world, MarbleSource::kLidar, m.sphere_radius});
  }
  fusion_.addDetections(tick, detections);
  fusion_.checkScan(tick, scan, robot);
  map_.integrate(scan, robot, on_marble);
  return result;
}

std::vector<CameraMarble> Pipeline::processFrame(std::int64_t tick, const CameraFrame& frame,
                                                 const Pose2D& robot) {
  std::vector<CameraMarble> marbles = camera_.detect(frame, robot);
  std::vector<MarbleDetection> detections;
  for (const CameraMarble& m : marbles) {
    detections.push_back(
        {m.world, MarbleSource::kCamera, config_.camera.sphere_radius, m.distance});
  }
  fusion_.addDetections(tick, detections);
  // What this frame could see: the narrower half of its width either side of the axis.
  const double half_width = std::min(frame.cx + 0.5, frame.width - 0.5 - frame.cx);
  fusion_.checkFrame({frame.mount_x, std::atan2(half_width, frame.fx)}, robot);
  return marbles;
}

// Every key optional; an unknown key or a bad value is an InputError naming the file and
// the key (the one rule of common/config_file.h).
PipelineConfig loadPipelineConfig(const std::string& path) {
  ConfigMap root = ConfigMap::load(path);
  PipelineConfig c;
  std::string algorithm = algorithmName(c.line_algorithm);
  root.read("line_algorithm", &algorithm);
  const auto parsed = parseAlgorithm(algorithm);
  if (!parsed) throw InputError(path, "line_algorithm", "incremental or split_and_merge");
  c.line_algorithm = *parsed;
  root.read("expected_beams", &c.expected_beams);
  root.read("expected_width", &c.expected_width);
  root.read("expected_height", &c.expected_height);
  // "auto" (estimated from each sweep) or a fixed σ in metres.
  std::string noise = "auto";
  root.read("lidar_noise_sigma", &noise);
  if (noise != "auto") {
    double sigma = -1.0;
    root.read("lidar_noise_sigma", &sigma);
    if (!(sigma >= 0)) throw InputError(path, "lidar_noise_sigma", "auto or a σ >= 0 m");
    c.noise.estimate = false;
    c.noise.fixed_sigma = c.lines.noise_sigma = c.lidar.noise_sigma = sigma;
  }
  ConfigMap lines = root.section("lines");
  lines.read("theta_max", &c.lines.theta_max);
  lines.read("theta_sigmas", &c.lines.theta_sigmas);
  lines.read("distance_base", &c.lines.distance_base);
  lines.read("min_points", &c.lines.min_points);
  lines.read("min_length", &c.lines.min_length);
  lines.read("merge_alpha", &c.lines.merge_alpha);
  lines.read("max_alpha_sigma", &c.lines.max_alpha_sigma);
  lines.finish();
  ConfigMap marbles = root.section("marbles");
  marbles.read("sphere_radius", &c.lidar.sphere_radius);
  c.camera.sphere_radius = c.lidar.sphere_radius;
  marbles.read("lidar_min_points", &c.lidar.min_points);
  marbles.read("camera_min_inliers", &c.camera.min_inliers);
  marbles.finish();
  ConfigMap fusion = root.section("fusion");
  fusion.read("gate", &c.fusion.gate);
  fusion.read("confirm_hits", &c.fusion.confirm_hits);
  fusion.read("drop_misses", &c.fusion.drop_misses);
  fusion.read("camera_confirms", &c.fusion.camera_confirms);
  fusion.read("camera_refute", &c.fusion.camera_refute);
  fusion.read("candidate_confidence", &c.fusion.candidate_confidence);
  fusion.finish();
  ConfigMap map = root.section("map");
  map.read("resolution", &c.map.resolution);
  map.read("width", &c.map.width);
  map.read("height", &c.map.height);
  if (map.has("origin")) {
    const std::vector<double> origin = map.numbers("origin", 2);
    c.map.origin = Vec2(origin[0], origin[1]);
  }
  map.finish();
  root.finish();
  if (!(c.map.resolution > 0) || c.map.width <= 0 || c.map.height <= 0 ||
      static_cast<double>(c.map.width) * c.map.height > 5e7) {
    throw InputError(path, "map", "resolution must be > 0 and width × height in 1..5e7 cells");
  }
  if (c.expected_beams <= 0) throw InputError(path, "expected_beams", "must be > 0");
  return c;
}

}  // namespace marblebot::perception
