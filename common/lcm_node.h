// The thin LCM layer every node uses: one LCM handle, typed subscriptions that count
// decode errors instead of crashing, HEARTBEAT at 1 Hz of wall time, and a clean exit on
// SIGINT/SIGTERM. It also keeps the node's TickLedger (inputs answered, late, skipped) and
// TickTiming (decode, compute, encode, send), reported in HEARTBEAT and summary(). The
// logic a node runs lives in its part's library, not here.
//
// One interface, three transports, chosen by the URL alone (as Drake's DrakeLcmInterface
// has DrakeLcm and DrakeLcmLog): `udpm://...` the network, `memq://` LCM's in-process
// queue, `file://LOG[?out=OUT]` a recorded log fed in order as fast as the node handles
// it (common/lcm_log_feed.h; spinOnce returns false at its end). A node has no other code
// path for logs.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <lcm/lcm-cpp.hpp>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/lcm_log_feed.h"
#include "common/log_limit.h"
#include "common/tick_ledger.h"
#include "common/tick_timing.h"

namespace marblebot {

// LCM could not be opened; what() says why and how to fix it.
class LcmUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A CAMERA frame is 230 KB, several LCM fragments; the kernel's default UDP receive
// buffer (about 208 KB) cannot hold one, so a busy receiver drops frames. Nodes ask for
// this much on udpm URLs that do not set recv_buf_size themselves (the kernel caps it at
// net.core.rmem_max).
inline constexpr int kReceiveBufferBytes = 4 * 1024 * 1024;
// Messages LCM keeps waiting per subscription (its default is 30, beyond which it drops
// them without a word); the kernel's receive buffer bounds a burst before that.
inline constexpr int kQueueCapacity = 200;
// `url` with recv_buf_size=kReceiveBufferBytes added when it is a udpm URL without one.
std::string withReceiveBuffer(const std::string& url);

// Decodes one message as a node's subscription does: false for bytes that are not a Msg
// (wrong fingerprint, truncated, a length field the bytes cannot hold), never a throw.
// The fuzz targets (test/fuzz/) decode through it too.
template <class Msg>
bool decodeMessage(const void* data, std::size_t size, Msg& msg) noexcept {
  if (size > static_cast<std::size_t>(std::numeric_limits<int>::max())) return false;
  try {
    return msg.decode(data, 0, static_cast<int>(size)) >= 0;
  } catch (...) {  // std::bad_alloc: a decoder must not take a node down with it
    return false;
  }
}

struct NodeCounters {
  std::int64_t messages_in = 0;
  std::int64_t decode_errors = 0;
  std::int64_t dropped = 0;
  std::int64_t test_lost = 0;  // dropped on purpose by MARBLEBOT_TEST_LOSS (tests only)
};

// MARBLEBOT_TEST_LOSS="RATE[:SEED[:CHANNEL,...]]": a fault-injection test's packet loss
// where the kernel has no netem. Every received message (on the channels listed, or on
// all) is dropped with probability RATE (0..1) before it is decoded, by a seeded draw, so
// a lossy run is repeatable. Unset or empty: no loss. Throws std::invalid_argument naming
// the variable on a malformed value.
struct TestLoss {
  double rate = 0.0;
  std::uint64_t seed = 1;
  std::set<std::string> channels;  // empty: every channel
};
TestLoss parseTestLoss(const char* value);

class LcmNode {
 public:
  // Opens LCM at `url` (see resolveLcmUrl) and installs the SIGINT/SIGTERM handlers.
  // Throws LcmUnavailable with the fix when the UDP multicast self-test fails, InputError
  // naming the file when a log URL's file cannot be opened.
  LcmNode(std::string name, const std::string& url);
  ~LcmNode();
  LcmNode(const LcmNode&) = delete;
  LcmNode& operator=(const LcmNode&) = delete;

  const std::string& name() const { return name_; }
  // True when the node reads a log (a file:// URL).
  bool readsLog() const { return log_ != nullptr; }
  lcm::LCM& lcm() { return *lcm_; }

  // Calls `handler` with every message on `channel` that decodes as Msg; a message that
  // does not decode is counted as a decode error and dropped. A handler that throws has
  // its message counted as dropped (the first few logged): an exception must not unwind
  // through liblcm's C dispatch, and one bad message must not stop the node.
  template <class Msg>
  void subscribe(const std::string& channel, std::function<void(const Msg&)> handler) {
    auto raw = [this, channel, handler = std::move(handler)](const lcm::ReceiveBuffer* buffer) {
      Msg msg;
      const auto start = Clock::now();
      const bool ok = decodeMessage(buffer->data, buffer->data_size, msg);
      timing_.decode_ms += msSince(start);
      if (!ok) {
        noteDecodeError(channel);
        return;
      }
      ++counters_.messages_in;
      last_receive_utime_ = buffer->recv_utime;
      handler(msg);
    };
    subscribeRaw(channel, std::move(raw));
  }
  // Raw bytes of every message on `channel` (no decoding, no counting; a handler that
  // throws is caught and counted as dropped, as above).
  void subscribeRaw(const std::string& channel,
                    std::function<void(const lcm::ReceiveBuffer*)> handler);

  // Encodes into a buffer kept between calls, then sends: the two are timed apart.
  template <class Msg>
  void publish(const std::string& channel, const Msg& msg) {
    ++published_[channel];
    const auto start = Clock::now();
    const int size = msg.getEncodedSize();
    if (encode_buffer_.size() < static_cast<std::size_t>(size)) encode_buffer_.resize(size);
    if (msg.encode(encode_buffer_.data(), 0, size) < 0) {
      throw std::runtime_error("cannot encode a message for " + channel);
    }
    const auto encoded = Clock::now();
    lcm_->publish(channel, encode_buffer_.data(), static_cast<unsigned int>(size));
    if (log_) log_->record(channel, encode_buffer_.data(), static_cast<unsigned int>(size));
    timing_.encode_ms += msBetween(start, encoded);
    timing_.send_ms += msSince(encoded);
  }

  // Handles at most one message, waiting up to `timeout_ms`; sends a HEARTBEAT when one is
  // due. Returns false once a stop was requested, or (a log URL) once the log has ended.
  bool spinOnce(int timeout_ms = 100);
  // spinOnce until a stop is requested.
  void spin();
  // Handles every message already waiting, without blocking; returns how many. A
  // realtime node calls it before acting, so that it acts on the newest input only.
  int drain();

  // Watches for the simulator: once it has been heard (HEARTBEAT of marblebot-sim,
  // SIM_STATUS or POSE_TRUTH), silence for `silence_s` of wall time is logged once and the node's
  // state becomes "waiting_for_sim" (in HEARTBEAT) until it is heard again. The node keeps blocking
  // in spinOnce meanwhile: waiting costs no CPU. A liveness check, so wall time.
  void watchSim(double silence_s = 3.0);
  bool simSilent() const { return sim_silent_; }

  // Messages published per channel (HEARTBEAT included), in summary() as "published":
  // what a recording of the run must hold.
  const std::map<std::string, std::int64_t>& published() const { return published_; }

  // A message decoded but was rejected (out of range, wrong size, ...).
  void countDropped() { ++counters_.dropped; }
  const NodeCounters& counters() const { return counters_; }
  // What the HEARTBEAT reports: the node's latest simulation time, tick and state.
  void setSimTime(std::int64_t utime) { sim_utime_ = utime; }
  void setLastTick(std::int64_t tick) { last_tick_ = tick; }
  void setState(std::string state) { state_ = std::move(state); }
  // Sends a HEARTBEAT now (also done at 1 Hz by spinOnce).
  void publishHeartbeat();

  // Inputs answered, late, skipped (see common/tick_ledger.h), in HEARTBEAT and summary().
  TickLedger& ledger() { return ledger_; }
  const TickLedger& ledger() const { return ledger_; }
  // Time spent in handlers counts as the node's compute (less decoding and publishing);
  // work outside a handler (a realtime node's act after drain(), the sim's loop) is
  // counted through timeWork. endTick closes the sample of one answered tick.
  template <class F>
  void timeWork(F&& work) {
    const auto start = Clock::now();
    const double codec = timing_.codecMs();
    work();
    timing_.addCompute(msSince(start) - (timing_.codecMs() - codec));
  }
  void endTick();
  // When LCM received the message being handled (its receive thread's wall clock, µs):
  // latency measurements compare it with the sender's wall clock on the same machine.
  std::int64_t lastReceiveUtime() const { return last_receive_utime_; }
  TickTiming& timing() { return timing_; }
  const TickTiming& timing() const { return timing_; }
  // The exit summary, one JSON object: counters, the ledger per stream, the timing.
  std::string summaryJson() const;
  // True while the kernel drops the messages this node does not subscribe to before they
  // reach the process (common/lcm_datagram_filter.h); with dropsLargeMessages(), also
  // every message bigger than one datagram (it subscribes to no CAMERA or MAP).
  bool filtersChannels() const { return filter_on_; }
  bool dropsLargeMessages() const { return filter_on_ && !needs_large_; }
  // Datagrams the kernel dropped on liblcm's receive socket (filtered, or a full buffer);
  // -1 off udpm.
  long kernelDrops() const;

  // True once SIGINT or SIGTERM arrived (or requestStop was called).
  static bool stopRequested();
  static void requestStop();

 private:
  using Clock = std::chrono::steady_clock;
  static double msBetween(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  }
  static double msSince(Clock::time_point a) { return msBetween(a, Clock::now()); }
  void noteDecodeError(const std::string& channel);
  void noteHandlerError(const std::string& channel, const char* what);
  void heartbeatIfDue();
  bool spinLogOnce();
  void checkSim();
  bool loseForTest(const std::string& channel);
  void findReceiveSocket(const std::set<int>& before);
  void updateChannelFilter(const std::string& channel);

  // LCM 1.3.1 takes only plain function pointers: each handler lives here and a static
  // trampoline calls it.
  using RawHandler = std::function<void(const lcm::ReceiveBuffer*)>;
  struct Subscription {
    LcmNode* node;
    RawHandler handler;
  };
  static void trampoline(const lcm::ReceiveBuffer* buffer, const std::string& channel,
                         Subscription* subscription);

  std::string name_;
  std::unique_ptr<lcm::LCM> lcm_;
  std::unique_ptr<LogFeed> log_;  // set for a file:// URL
  std::vector<std::unique_ptr<Subscription>> handlers_;
  NodeCounters counters_;
  TickLedger ledger_;
  TickTiming timing_;
  std::vector<std::uint8_t> encode_buffer_;
  std::int64_t last_receive_utime_ = 0;
  double cpu_at_first_tick_ms_ = -1.0;  // process CPU time when the first tick closed
  LogLimit decode_log_{3};
  LogLimit handler_log_{3};
  std::int64_t sim_utime_ = 0;
  std::int64_t last_tick_ = -1;
  std::string state_ = "running";
  std::chrono::steady_clock::time_point next_heartbeat_{};
  std::map<std::string, std::int64_t> published_;
  TestLoss loss_;
  std::mt19937_64 loss_rng_;
  double sim_silence_s_ = -1.0;  // < 0: not watching
  bool sim_heard_ = false, sim_silent_ = false;
  std::string state_before_silence_;
  Clock::time_point sim_last_heard_{};
  // The kernel-side filter of large messages (udpm only; recv_fd_ is liblcm's socket).
  int udpm_port_ = -1;
  int recv_fd_ = -1;
  bool needs_large_ = false, filter_on_ = false, filter_allowed_ = true;
  std::vector<std::string> channels_;  // subscribed, plain names; a regex clears the filter
};

}  // namespace marblebot
