#include "perception/marble_fusion.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace marblebot::perception {

void MarbleFusion::updateConfidence(MarbleTrack* t) const {
  const double full = 1.0 - std::exp(-t->hits() / config_.tau);
  const bool unconfirmed = config_.camera_confirms && (t->camera_hits == 0 || t->lidar_hits == 0);
  t->confidence = unconfirmed ? config_.candidate_confidence * full : full;
}

void MarbleFusion::addDetections(std::int64_t tick,
                                 const std::vector<MarbleDetection>& detections) {
  std::vector<bool> taken(tracks_.size(), false);
  for (const MarbleDetection& d : detections) {
    if (config_.camera_confirms && d.source == MarbleSource::kCamera &&
        d.range > config_.camera_confirm_range)
      continue;
    std::size_t best = tracks_.size();
    double best_dist = config_.gate;
    for (std::size_t i = 0; i < tracks_.size(); ++i) {
      const double dist = (tracks_[i].position - d.world).norm();
      if (!taken[i] && dist < best_dist) best = i, best_dist = dist;
    }
    if (best == tracks_.size()) {
      MarbleTrack t;
      t.id = next_id_++;
      t.position = d.world;
      t.radius = d.radius;
      t.first_tick = tick;
      tracks_.push_back(t);
      taken.push_back(true);
      best = tracks_.size() - 1;
    } else {
      taken[best] = true;
      MarbleTrack& t = tracks_[best];
      // A running mean, lidar sightings weigh more (they place the centre better).
      const double w = d.source == MarbleSource::kLidar ? 1.0 : config_.camera_weight;
      const double total = std::min(10.0, t.lidar_hits + config_.camera_weight * t.camera_hits);
      const double k = w / (total + w);
      t.position += k * (d.world - t.position);
      t.radius += k * (d.radius - t.radius);
    }
    MarbleTrack& t = tracks_[best];
    if (d.source == MarbleSource::kLidar) {
      ++t.lidar_hits;
    } else {
      ++t.camera_hits;  // the camera saw blue there: confirmed, refuted or not before
      t.camera_misses = 0;
      t.refuted = false;
    }
    t.misses = 0;
    t.last_seen_tick = tick;
    updateConfidence(&t);
  }
}

void MarbleFusion::checkScan(std::int64_t tick, const Scan& scan, const Pose2D& robot) {
  if (scan.ranges.empty() || scan.angle_increment == 0.0) return;
  last_scan_ = scan;
  last_scan_pose_ = robot;
  have_scan_ = true;
  const int beams = static_cast<int>(scan.ranges.size());
  // Did this sweep look through the track's place? Out of range, out of view, hidden, no
  // reading, or a return at the marble: no.
  auto looksThrough = [&](const MarbleTrack& t) {
    const Vec2 local = toLocal(robot, t.position) - scan.mount;
    const double dist = local.norm();
    if (dist > config_.look_range) return false;
    const double bearing = std::atan2(local.y(), local.x());
    const int beam =
        static_cast<int>(std::lround((bearing - scan.angle_min) / scan.angle_increment));
    if (beam < 0 || beam >= beams) return false;
    double range = scan.ranges[static_cast<std::size_t>(beam)];
    if (std::isnan(range)) return false;
    if (std::isinf(range)) range = scan.range_max;
    return range > dist + config_.look_margin;
  };
  // `misses` counts consecutive sweeps that looked through the place: any other sweep
  // ends the run, so looks through it spread over a long time (a flickering beam at the
  // edge of a marble) do not add up to a removal.
  std::erase_if(tracks_, [&](MarbleTrack& t) {
    if (t.last_seen_tick == tick) return false;
    t.misses = looksThrough(t) ? t.misses + 1 : 0;
    return t.misses >= config_.drop_misses;
  });
}

// In the frame's field of view as a whole disc, in the camera's range, and not behind
// anything nearer in the last sweep (its beams over the middle half of the disc all reach
// it): a marble there fills tens of pixels, and the detector finds 95 % of those.
bool MarbleFusion::cameraShouldSee(const MarbleTrack& t, const CameraView& view,
                                   const Pose2D& robot) const {
  const Vec2 local = toLocal(robot, t.position) - Vec2(view.mount_x, 0.0);
  const double dist = local.norm();
  if (dist > config_.camera_check_range || dist < config_.camera_check_min_range) return false;
  const double angular_radius = std::asin(std::min(1.0, t.radius / dist));
  if (std::abs(std::atan2(local.y(), local.x())) + angular_radius > view.half_fov) return false;
  if (!have_scan_) return false;  // nothing tells whether it is hidden
  const Scan& s = last_scan_;
  const Vec2 at = toLocal(last_scan_pose_, t.position) - s.mount;
  const double range = at.norm(), bearing = std::atan2(at.y(), at.x());
  const double half = 0.5 * std::asin(std::min(1.0, t.radius / std::max(range, t.radius)));
  const int first = static_cast<int>(std::ceil((bearing - half - s.angle_min) / s.angle_increment));
  const int last = static_cast<int>(std::floor((bearing + half - s.angle_min) / s.angle_increment));
  const int beams = static_cast<int>(s.ranges.size());
  if (last < 0 || first >= beams) return false;  // outside the sweep: cannot tell
  for (int b = std::max(first, 0); b <= std::min(last, beams - 1); ++b) {
    const double r = s.ranges[static_cast<std::size_t>(b)];
    if (std::isnan(r)) return false;
    if (r < range - t.radius - config_.hidden_margin) return false;  // something nearer
  }
  return true;
}

void MarbleFusion::checkFrame(const CameraView& view, const Pose2D& robot) {
  if (!config_.camera_confirms) return;
  for (MarbleTrack& t : tracks_) {
    if (t.camera_hits > 0) continue;  // seen once: the camera's misses do not undo it
    if (!cameraShouldSee(t, view, robot)) continue;
    if (++t.camera_misses >= config_.camera_refute) t.refuted = true;
    updateConfidence(&t);
  }
}

bool MarbleFusion::markCollected(const Vec2& where) {
  auto best = tracks_.end();
  double best_dist = config_.collected_gate;
  for (auto it = tracks_.begin(); it != tracks_.end(); ++it) {
    const double dist = (it->position - where).norm();
    if (dist < best_dist) best = it, best_dist = dist;
  }
  if (best == tracks_.end()) return false;
  tracks_.erase(best);
  return true;
}

TrackStatus MarbleFusion::status(const MarbleTrack& t) const {
  if (t.hits() < config_.confirm_hits) return TrackStatus::kUnpublished;
  if (!config_.camera_confirms || (t.camera_hits > 0 && t.lidar_hits > 0))
    return TrackStatus::kConfirmed;
  return t.refuted ? TrackStatus::kUnpublished : TrackStatus::kCandidate;
}

std::vector<MarbleTrack> MarbleFusion::confirmed() const {
  std::vector<MarbleTrack> out;
  for (const MarbleTrack& t : tracks_) {
    if (status(t) == TrackStatus::kConfirmed) out.push_back(t);
  }
  return out;
}

std::vector<MarbleTrack> MarbleFusion::published() const {
  std::vector<MarbleTrack> out;
  for (const MarbleTrack& t : tracks_) {
    if (status(t) != TrackStatus::kUnpublished) out.push_back(t);
  }
  return out;
}

}  // namespace marblebot::perception
