// Where a node's wall time goes, for the whole-chain benchmark (docs/benchmarks.md, "The
// whole chain"): totals of decoding, the node's own work (compute), encoding and sending,
// and the compute of each answered tick, whose percentiles go in HEARTBEAT and the exit
// summary. Measured, never decided on: no node's logic reads these.
// Plain C++, no LCM: the caller passes durations in.
#pragma once

#include <cstdint>
#include <vector>

namespace marblebot {

// Durations in milliseconds; percentiles over every sample (a run of 18,000 ticks keeps
// 72 KB, and sorting a copy at 1 Hz for the HEARTBEAT costs well under a millisecond).
class DurationSamples {
 public:
  void add(double ms) { samples_.push_back(static_cast<float>(ms)); }
  std::int64_t count() const { return static_cast<std::int64_t>(samples_.size()); }
  // The q-quantile (0..1, nearest rank); 0 without samples.
  double quantile(double q) const;
  double mean() const;

 private:
  std::vector<float> samples_;
};

struct TickTiming {
  double decode_ms = 0.0;   // totals since start
  double compute_ms = 0.0;  // the node's own work: handlers less their decoding and publishing
  double encode_ms = 0.0;
  double send_ms = 0.0;          // lcm publish of the encoded bytes (syscalls, fragmenting)
  DurationSamples tick_compute;  // compute per answered tick

  // Work since the previous endTick() becomes one tick's sample.
  void endTick() {
    tick_compute.add(open_tick_ms_);
    open_tick_ms_ = 0.0;
  }
  void addCompute(double ms) {
    compute_ms += ms;
    open_tick_ms_ += ms;
  }
  // decode + encode + send so far: what a handler's own time is measured against.
  double codecMs() const { return decode_ms + encode_ms + send_ms; }

 private:
  double open_tick_ms_ = 0.0;
};

}  // namespace marblebot
