// One marble list in the world frame from both detectors. Detections are associated with
// the nearest track inside a gate; a track's confidence grows with its sightings from
// either sensor (1 − exp(−hits / tau)); it is dropped when the simulator reports the
// marble collected, or when the lidar looks through the place where it should be in a
// number of consecutive sweeps (a beam towards it returns from well behind it).
#pragma once

#include <cstdint>
#include <vector>

#include "common/geometry.h"
#include "perception/scan_points.h"

namespace marblebot::perception {

enum class MarbleSource : std::int8_t { kLidar = 1, kCamera = 2 };

struct MarbleDetection {
  Vec2 world;
  MarbleSource source = MarbleSource::kLidar;
  double radius = 0.5;  // m, estimated sphere radius
};

struct MarbleTrack {
  int id = 0;
  Vec2 position;
  double radius = 0.5;
  int lidar_hits = 0;
  int camera_hits = 0;
  int misses = 0;  // consecutive sweeps that looked through its place
  double confidence = 0.0;
  std::int64_t first_tick = 0;
  std::int64_t last_seen_tick = 0;

  int hits() const { return lidar_hits + camera_hits; }
};

struct FusionConfig {
  double gate = 0.8;            // m, association distance
  double tau = 3.0;             // sightings for confidence 1 − 1/e
  int confirm_hits = 2;         // a track is published from this many sightings
  int drop_misses = 4;          // consecutive look-throughs that remove a track
  double collected_gate = 1.2;  // m, a MARBLE_EVENT removes the nearest track within this
  double look_range = 8.0;      // m, the lidar look-through test applies within this
  double look_margin = 0.6;     // m, a beam beyond centre + margin looked through it
  double camera_weight = 0.3;   // position update weight of a camera sighting vs lidar
};

class MarbleFusion {
 public:
  explicit MarbleFusion(FusionConfig config = {}) : config_(config) {}

  // Associates one sensor's detections of `tick`.
  void addDetections(std::int64_t tick, const std::vector<MarbleDetection>& detections);
  // Negative evidence: tracks not seen at `tick` whose place the scan looked through.
  void checkScan(std::int64_t tick, const Scan& scan, const Pose2D& robot);
  // A marble was collected near `where`: the nearest track inside the gate goes.
  bool markCollected(const Vec2& where);

  const std::vector<MarbleTrack>& tracks() const { return tracks_; }
  // Tracks with at least confirm_hits sightings.
  std::vector<MarbleTrack> confirmed() const;
  const FusionConfig& config() const { return config_; }

 private:
  FusionConfig config_;
  std::vector<MarbleTrack> tracks_;
  int next_id_ = 0;
};

}  // namespace marblebot::perception
