// One marble list in the world frame from both detectors. Detections are associated with
// the nearest track inside a gate; a track's confidence grows with its sightings from
// either sensor (1 − exp(−hits / tau)); it is dropped when the simulator reports the
// marble collected, or when the lidar looks through the place where it should be in a
// number of consecutive sweeps (a beam towards it returns from well behind it).
//
// Both sensors confirm: a marble is blue, and on ragged walls and furniture the lidar finds
// arcs that fit a marble (on a cluttered office map many of its detections are such arcs),
// while the camera, on clutter, fits an occasional cone to a sliver of a marble far from it.
// A track seen by one sensor only is a *candidate*, published with a low confidence so that
// the lidar's wide view (and the camera's long one) still tell the mission where to look;
// seen by both, it is confirmed. A lidar-only candidate the camera should have seen (in its
// field of view, in range, not hidden behind something nearer in the last sweep) and did
// not, in `camera_refute` frames, is *refuted*: kept, so that the lidar's further arcs there
// stay unpublished, until a camera sighting revives it. A camera-only candidate the lidar
// looks through goes by the look-through rule above.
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
  double range = 0.0;   // m from the sensor (0: not known)
};

struct MarbleTrack {
  int id = 0;
  Vec2 position;
  double radius = 0.5;
  int lidar_hits = 0;
  int camera_hits = 0;
  int misses = 0;         // consecutive sweeps that looked through its place
  int camera_misses = 0;  // frames that should have seen it and did not, since its last sighting
  bool refuted = false;   // a lidar-only track the camera looked at and did not see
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
  // Confirmation by both sensors. Off: every track with confirm_hits sightings is a marble
  // (the behaviour before clutter).
  bool camera_confirms = true;
  int camera_refute = 2;                // frames that should have seen a candidate: refuted
  double camera_check_range = 8.0;      // m, the camera finds a marble (≥ 20 px) well within this
  double camera_check_min_range = 1.0;  // m, closer the marble overfills the frame
  double candidate_confidence = 0.3;    // a candidate's confidence is this × a confirmed one's
  double hidden_margin = 0.3;           // m, a beam this much short of the marble hides it
  // m: a camera sighting farther than this is left out (its range error, 5 % of the distance,
  // nears the gate, so it could confirm a lidar arc beside the marble it saw).
  double camera_confirm_range = 8.0;
};

// What the camera of one frame could see: its mount and half the horizontal field of view.
struct CameraView {
  double mount_x = 0.2;      // m, robot frame
  double half_fov = 0.5236;  // rad
};

// Published tracks: confirmed (both sensors), or candidates (one sensor, not refuted).
enum class TrackStatus { kUnpublished, kCandidate, kConfirmed };

class MarbleFusion {
 public:
  explicit MarbleFusion(FusionConfig config = {}) : config_(config) {}

  // Associates one sensor's detections of `tick`.
  void addDetections(std::int64_t tick, const std::vector<MarbleDetection>& detections);
  // Negative evidence: tracks not seen at `tick` whose place the scan looked through. The
  // sweep is kept for the camera's occlusion test.
  void checkScan(std::int64_t tick, const Scan& scan, const Pose2D& robot);
  // Negative evidence of a frame, after addDetections of its detections: candidates it
  // should have seen and did not.
  void checkFrame(const CameraView& view, const Pose2D& robot);
  // A marble was collected near `where`: the nearest track inside the gate goes.
  bool markCollected(const Vec2& where);

  const std::vector<MarbleTrack>& tracks() const { return tracks_; }
  TrackStatus status(const MarbleTrack& track) const;
  // Tracks both sensors saw (or, with camera_confirms off, every track) with at least
  // confirm_hits sightings.
  std::vector<MarbleTrack> confirmed() const;
  // What MARBLES carries: the confirmed tracks and the candidates, in track order.
  std::vector<MarbleTrack> published() const;
  const FusionConfig& config() const { return config_; }

 private:
  bool cameraShouldSee(const MarbleTrack& track, const CameraView& view, const Pose2D& robot) const;
  void updateConfidence(MarbleTrack* track) const;

  FusionConfig config_;
  std::vector<MarbleTrack> tracks_;
  int next_id_ = 0;
  Scan last_scan_;  // for the camera's occlusion test
  Pose2D last_scan_pose_;
  bool have_scan_ = false;
};

}  // namespace marblebot::perception
