#include "perception/sensor_pairing.h"

#include <algorithm>
#include <iterator>

namespace marblebot::perception {

namespace {

const char* sensorName(Sensor sensor) { return sensor == Sensor::kScan ? "scan" : "frame"; }

}  // namespace

void SensorPairing::addPose(std::int64_t tick, const Pose2D& pose) {
  restartIfBehind(tick, newest_pose_);
  poses_[tick] = pose;
  newest_pose_ = std::max(newest_pose_, tick);
  while (poses_.size() > config_.max_poses) poses_.erase(poses_.begin());
  resolve();
}

bool SensorPairing::addScan(std::int64_t tick) { return add(&scans_, &newest_scan_, tick); }

bool SensorPairing::addFrame(std::int64_t tick) { return add(&frames_, &newest_frame_, tick); }

bool SensorPairing::add(std::deque<std::int64_t>* queue, std::int64_t* newest, std::int64_t tick) {
  if (tick == *newest) return false;  // re-sent: processed, dropped or waiting already
  restartIfBehind(tick, *newest);
  queue->push_back(tick);
  *newest = tick;
  resolve();
  return true;
}

std::vector<PairingEvent> SensorPairing::takeEvents() {
  std::vector<PairingEvent> out;
  out.swap(events_);
  return out;
}

std::optional<Pose2D> SensorPairing::poseFor(std::int64_t tick, bool* final) const {
  *final = true;
  const auto own = poses_.find(tick);
  if (own != poses_.end()) return own->second;
  if (poses_.empty() || poses_.rbegin()->first < tick) {
    *final = false;  // its own pose may still come
    return std::nullopt;
  }
  // A newer pose came first: the own one is lost. The latest earlier pose is where the
  // robot was closest before the sensor fired.
  const auto later = poses_.lower_bound(tick);
  if (later == poses_.begin()) return std::nullopt;
  return std::prev(later)->second;
}

void SensorPairing::restartIfBehind(std::int64_t tick, std::int64_t newest) {
  if (tick < newest) restart(tick);
}

void SensorPairing::restart(std::int64_t tick) {
  // What waits belongs to the old stream: dropped under its number, then the new one.
  const std::string why = "the sensor stream restarted at tick " + std::to_string(tick);
  for (std::int64_t t : scans_) emitDrop(Sensor::kScan, t, "restart", why);
  for (std::int64_t t : frames_) emitDrop(Sensor::kFrame, t, "restart", why);
  ++restarts_;
  PairingEvent e;
  e.action = PairingEvent::Action::kRestart;
  e.stream = restarts_;
  e.tick = tick;
  events_.push_back(e);
  scans_.clear();
  frames_.clear();
  poses_.clear();
  newest_pose_ = newest_scan_ = newest_frame_ = last_scan_done_ = -1;
}

void SensorPairing::resolve() {
  bool progress = true;
  while (progress) {
    progress = false;
    // The oldest scan, once its pose is settled or too many wait; the frames of its tick
    // and before go first.
    if (!scans_.empty()) {
      bool final = false;
      const std::int64_t s = scans_.front();
      if (poseFor(s, &final) || final || scans_.size() > config_.max_waiting) {
        while (!frames_.empty() && frames_.front() <= s) release(&frames_, Sensor::kFrame);
        release(&scans_, Sensor::kScan);
        last_scan_done_ = s;
        progress = true;
        continue;
      }
    }
    // A frame whose scan tick is past (late, or camera ticks without a scan), once its pose
    // is settled; or the oldest when too many wait (a camera without a lidar).
    if (!frames_.empty()) {
      bool final = false;
      const std::int64_t f = frames_.front();
      const bool settled = poseFor(f, &final) || final;
      if ((f <= last_scan_done_ && settled) || frames_.size() > config_.max_waiting) {
        release(&frames_, Sensor::kFrame);
        progress = true;
      }
    }
  }
}

void SensorPairing::release(std::deque<std::int64_t>* queue, Sensor sensor) {
  const std::int64_t tick = queue->front();
  queue->pop_front();
  bool final = false;
  if (auto pose = poseFor(tick, &final)) return emitProcess(sensor, tick, *pose);
  emitDrop(sensor, tick, "no_pose",
           std::string("no pose for the ") + sensorName(sensor) + " of tick " +
               std::to_string(tick) +
               (final ? " (a later pose came, no earlier one)"
                      : " (" + std::to_string(config_.max_waiting) + " more waiting)"));
}

void SensorPairing::emitProcess(Sensor sensor, std::int64_t tick, const Pose2D& pose) {
  PairingEvent e;
  e.action = PairingEvent::Action::kProcess;
  e.sensor = sensor;
  e.stream = restarts_;
  e.tick = tick;
  e.pose = pose;
  events_.push_back(e);
}

void SensorPairing::emitDrop(Sensor sensor, std::int64_t tick, const std::string& kind,
                             const std::string& why) {
  PairingEvent e;
  e.action = PairingEvent::Action::kDrop;
  e.sensor = sensor;
  e.stream = restarts_;
  e.tick = tick;
  e.kind = kind;
  e.why = why;
  events_.push_back(e);
}

}  // namespace marblebot::perception
