// Which pose goes with which scan and camera frame, and in what order they are processed.
// Ticks only, no payloads: the node keeps the messages by tick and does what the events
// say. The rules (docs/perception.md, "Running it"):
//  - a scan or frame waits for the pose of its own tick; once a newer pose has arrived and
//    its own did not, the latest earlier pose is used, and with no earlier pose it is
//    dropped (a later pose would place it where the robot was not yet);
//  - at most `max_waiting` scans (and as many frames) wait; beyond that the oldest goes
//    (with the pose it can have, else dropped);
//  - a frame of tick k is processed before the scan of tick k (so MARBLES of tick k
//    includes it), and waits for a scan of tick >= k, or for its own pose once a scan of a
//    later tick was processed;
//  - a scan or frame of a tick already processed or already waiting is a duplicate
//    (refused); a pose of a known tick replaces it;
//  - a tick lower than the newest one of the same stream means the stream restarted (a
//    simulator reset or a log replayed again): whatever waits is dropped and the pairing
//    starts over from that message.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/geometry.h"

namespace marblebot::perception {

enum class Sensor { kScan, kFrame };

struct PairingConfig {
  std::size_t max_waiting = 5;  // scans (and frames) waiting for their pose
  std::size_t max_poses = 200;  // poses kept (20 s at 10 Hz)
};

// What the node does next, in order.
struct PairingEvent {
  enum class Action {
    kProcess,  // process the message of `sensor` and `tick` with `pose`
    kDrop,     // drop it: `why` (counted by the node as kind `kind`)
    kRestart,  // the stream restarted at `tick`: state built on the old stream goes
  };
  Action action = Action::kProcess;
  Sensor sensor = Sensor::kScan;
  std::int64_t stream = 0;  // which stream the message came in (restarts() when added)
  std::int64_t tick = 0;
  Pose2D pose;
  std::string kind;  // kDrop: "no_pose" or "restart"
  std::string why;   // kDrop: one line
};

class SensorPairing {
 public:
  explicit SensorPairing(PairingConfig config = {}) : config_(config) {}

  void addPose(std::int64_t tick, const Pose2D& pose);
  // False when the message is refused at once: a duplicate of a tick processed or waiting.
  // An accepted message belongs to stream restarts() (read after the call): keep its
  // payload under (stream, tick), which no message of another stream shares.
  bool addScan(std::int64_t tick);
  bool addFrame(std::int64_t tick);

  // The events since the last call, in the order to act on them.
  std::vector<PairingEvent> takeEvents();

  std::size_t waitingScans() const { return scans_.size(); }
  std::size_t waitingFrames() const { return frames_.size(); }
  std::int64_t restarts() const { return restarts_; }

 private:
  // The pose for `tick`: its own, else the latest earlier one once a newer one arrived.
  // nullopt with `final` false: wait; with `final` true: there will be none.
  std::optional<Pose2D> poseFor(std::int64_t tick, bool* final) const;
  // Restarts when `tick` is below the newest tick of the stream.
  void restartIfBehind(std::int64_t tick, std::int64_t newest);
  void restart(std::int64_t tick);
  bool add(std::deque<std::int64_t>* queue, std::int64_t* newest, std::int64_t tick);
  void resolve();
  // Pops the oldest waiting message of `queue` with the pose it can have, else dropped.
  void release(std::deque<std::int64_t>* queue, Sensor sensor);
  void emitProcess(Sensor sensor, std::int64_t tick, const Pose2D& pose);
  void emitDrop(Sensor sensor, std::int64_t tick, const std::string& kind, const std::string& why);

  PairingConfig config_;
  std::map<std::int64_t, Pose2D> poses_;
  std::deque<std::int64_t> scans_;   // waiting, ascending ticks
  std::deque<std::int64_t> frames_;  // waiting, ascending ticks
  std::int64_t newest_pose_ = -1, newest_scan_ = -1, newest_frame_ = -1;
  std::int64_t last_scan_done_ = -1;  // tick of the last scan processed or dropped
  std::int64_t restarts_ = 0;
  std::vector<PairingEvent> events_;
};

}  // namespace marblebot::perception
