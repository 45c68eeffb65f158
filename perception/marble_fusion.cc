#include "perception/marble_fusion.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace marblebot::perception {

void MarbleFusion::addDetections(std::int64_t tick,
                                 const std::vector<MarbleDetection>& detections) {
  std::vector<bool> taken(tracks_.size(), false);
  for (const MarbleDetection& d : detections) {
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
    (d.source == MarbleSource::kLidar ? t.lidar_hits : t.camera_hits)++;
    t.misses = 0;
    t.last_seen_tick = tick;
    t.confidence = 1.0 - std::exp(-t.hits() / config_.tau);
  }
}

void MarbleFusion::checkScan(std::int64_t tick, const Scan& scan, const Pose2D& robot) {
  if (scan.ranges.empty() || scan.angle_increment == 0.0) return;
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

std::vector<MarbleTrack> MarbleFusion::confirmed() const {
  std::vector<MarbleTrack> out;
  for (const MarbleTrack& t : tracks_) {
    if (t.hits() >= config_.confirm_hits) out.push_back(t);
  }
  return out;
}

}  // namespace marblebot::perception
