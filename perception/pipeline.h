// Perception as one object, values in and values out: a sweep gives lines, lidar marbles,
// fusion updates and map updates; a camera frame gives camera marbles and fusion updates.
// The node (perception_main.cc) and the evaluation both drive this, so what is evaluated
// is what runs.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "perception/building_axes.h"
#include "perception/camera_marbles.h"
#include "perception/lidar_marbles.h"
#include "perception/line_extraction.h"
#include "perception/marble_fusion.h"
#include "perception/occupancy_map.h"
#include "perception/scan_noise.h"
#include "perception/scan_points.h"

namespace marblebot::perception {

enum class LineAlgorithm { kIncremental, kSplitAndMerge };

struct PipelineConfig {
  LineAlgorithm line_algorithm = LineAlgorithm::kSplitAndMerge;
  SegmentConfig segments;
  NoiseConfig noise;  // the σ the line and marble tolerances scale with
  LineConfig lines;
  LidarMarbleConfig lidar;
  BuildingAxesConfig axes;  // the building's axes the lidar's aligned corner tests use
  CameraMarbleConfig camera;
  FusionConfig fusion;
  OccupancyConfig map;
  int expected_beams = 200;  // a sweep with another count is dropped
  int expected_width = 320;  // a frame of another size is dropped
  int expected_height = 240;
};

// Loads a YAML configuration (every key optional; see perception/perception.yaml).
// Throws InputError naming the file and the key on a bad value.
PipelineConfig loadPipelineConfig(const std::string& path);

const char* algorithmName(LineAlgorithm algorithm);
// "incremental" or "split_and_merge"; nullopt otherwise.
std::optional<LineAlgorithm> parseAlgorithm(const std::string& name);

// Why a message is unusable: a short kind, so that the node counts each kind apart, and
// one line naming the field.
struct InputProblem {
  std::string kind;
  std::string why;
};

// Why a sweep is unusable (nullopt = usable). Kinds: "empty", "beam_count" (not
// config.expected_beams), "angles", "range_limits", "mount" (position or height not
// finite, height below the floor), "no_reading" (NaN or -inf everywhere; +inf everywhere
// is a clean open view).
std::optional<InputProblem> checkScan(const Scan& scan, const PipelineConfig& config);
// Why a frame is unusable. Kinds: "pixel_format" (not RGB8), "size" (not the expected
// width × height), "row_stride", "data" (shorter than row_stride × height), "intrinsics",
// "mount".
std::optional<InputProblem> checkFrame(const CameraFrame& frame, int pixel_format,
                                       std::size_t data_size, const PipelineConfig& config);

struct ScanResult {
  std::vector<Line> lines;  // robot frame
  std::vector<LidarMarble> marbles;
  double noise_sigma = 0.0;           // m, the σ the detectors used for this sweep
  std::optional<Vec2> building_axis;  // robot frame: the axes the lidar marble tests used
};

class Pipeline {
 public:
  explicit Pipeline(PipelineConfig config = {});

  ScanResult processScan(std::int64_t tick, const Scan& scan, const Pose2D& robot);
  std::vector<CameraMarble> processFrame(std::int64_t tick, const CameraFrame& frame,
                                         const Pose2D& robot);
  // Lines only (for the evaluation and the benchmark of each algorithm).
  std::vector<Line> extractLines(const std::vector<Segment>& segments, LineAlgorithm algorithm,
                                 double noise_sigma) const;

  MarbleFusion& fusion() { return fusion_; }
  const MarbleFusion& fusion() const { return fusion_; }
  OccupancyMap& map() { return map_; }
  const OccupancyMap& map() const { return map_; }
  const PipelineConfig& config() const { return config_; }

 private:
  PipelineConfig config_;
  CameraMarbleDetector camera_;
  MarbleFusion fusion_;
  OccupancyMap map_;
};

}  // namespace marblebot::perception
