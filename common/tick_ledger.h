// What a node did with each input it should answer: answered, answered late, or skipped
// (and why). Nothing a node leaves unanswered goes uncounted (issue 12): the counts go in
// its HEARTBEAT and its exit summary.
//
// Per input stream (SCAN, CAMERA, POSE_TRUTH, DRIVE, ...), on the message's tick:
//  - received(k): a gap in the ticks means messages lost before the node saw them (LCM
//    drops a subscription's oldest messages once 30 wait, and UDP drops what the socket
//    cannot hold): counted as skipped, reason "lost". The stride of a stream (a camera at
//    5 Hz on 10 Hz ticks has stride 2) is the smallest tick step seen so far; a stream
//    whose very first step is itself a gap is counted short until a true step is seen.
//    A tick below the newest one is a restart (simulator reset, log replayed): the
//    sequence starts over.
//  - answered(k): late when a newer input of the stream had already arrived by then.
//  - skipped(k, reason): the node decided not to answer k (a newer input superseded it in
//    realtime mode, no pose for it, ...).
// Plain C++, no LCM, no clock: tested alone.
#pragma once

#include <cstdint>
#include <map>
#include <string>

namespace marblebot {

struct StreamCounts {
  std::int64_t received = 0;
  std::int64_t answered = 0;
  std::int64_t late = 0;
  std::map<std::string, std::int64_t> skipped;  // by reason
  std::int64_t skippedTotal() const;
};

class TickLedger {
 public:
  // `gaps` false: a gap is not a loss here, because the node counts the missing ticks
  // itself (the lockstep sim's timeouts).
  void received(const std::string& stream, std::int64_t tick, bool gaps = true);
  void answered(const std::string& stream, std::int64_t tick);
  void skipped(const std::string& stream, const std::string& reason, std::int64_t count = 1);
  // An input that arrived after the node had given up waiting for it (the sim stepped on).
  void lateArrival(const std::string& stream) { ++streams_[stream].late; }

  // Sums over every stream.
  std::int64_t answered() const;
  std::int64_t skipped() const;
  std::int64_t late() const;
  const std::map<std::string, StreamCounts>& streams() const { return streams_; }
  // "SCAN: 950 answered, 0 late, skipped lost=3 superseded=2; ..."; "nothing" when empty.
  std::string summary() const;

 private:
  struct Sequence {
    std::int64_t newest = -1;
    std::int64_t stride = 0;  // 0: not known yet
  };
  std::map<std::string, StreamCounts> streams_;
  std::map<std::string, Sequence> sequences_;
};

}  // namespace marblebot
