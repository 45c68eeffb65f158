#include "common/lcm_node.h"

#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <marblebot/heartbeat_t.hpp>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/lcm_datagram_filter.h"
#include "common/log.h"
#include "common/rng.h"

namespace marblebot {
namespace {

std::atomic<bool> g_stop{false};

// The process's CPU time, every thread, user + system, ms.
std::pair<double, double> cpuMs() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto ms = [](const timeval& t) { return t.tv_sec * 1e3 + t.tv_usec * 1e-3; };
  return {ms(usage.ru_utime), ms(usage.ru_stime)};
}

// FNV-1a: the same number for a name with every standard library (std::hash is not).
std::uint64_t nameHash(const std::string& name) {
  std::uint64_t h = 1469598103934665603ull;
  for (const char c : name) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

extern "C" void onStopSignal(int) { g_stop.store(true); }

void installStopHandlers() {
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

std::string unavailableMessage(const std::string& url) {
  std::string message = "cannot open LCM at '" + url + "'";
  if (url.rfind("udpm://", 0) == 0) {
    message +=
        ": the UDP multicast self-test failed, most often because no multicast route "
        "exists. Fix: sudo ip link set lo multicast on && sudo ip route add 224.0.0.0/4 "
        "dev lo (or use --lcm-url memq:// for a single process)";
  }
  return message;
}

}  // namespace

std::string withReceiveBuffer(const std::string& url) {
  if (url.rfind("udpm://", 0) != 0 || url.find("recv_buf_size") != std::string::npos) return url;
  return url + (url.find('?') == std::string::npos ? "?" : "&") +
         "recv_buf_size=" + std::to_string(kReceiveBufferBytes);
}

namespace {

// A log URL runs the node on LCM's in-process queue, which the log feeds.
std::unique_ptr<LogFeed> openLog(const std::string& url) {
  const std::optional<LogUrl> log = parseLogUrl(url);
  return log ? std::make_unique<LogFeed>(*log) : nullptr;
}

}  // namespace

TestLoss parseTestLoss(const char* value) {
  TestLoss loss;
  if (value == nullptr || *value == '\0') return loss;
  const std::string text(value);
  const auto bad = [&] {
    return std::invalid_argument("MARBLEBOT_TEST_LOSS: '" + text +
                                 "' is not RATE[:SEED[:CHANNEL,...]] with RATE in [0, 1]");
  };
  std::size_t used = 0;
  try {
    loss.rate = std::stod(text, &used);
    if (used < text.size()) {
      if (text[used] != ':' || used + 1 == text.size()) throw bad();
      std::size_t seed_used = 0;
      loss.seed = std::stoull(text.substr(used + 1), &seed_used);
      std::size_t at = used + 1 + seed_used;
      if (at != text.size()) {
        if (text[at] != ':' || at + 1 == text.size()) throw bad();
        std::stringstream list(text.substr(at + 1));
        for (std::string channel; std::getline(list, channel, ',');) {
          if (channel.empty() || channel.find_first_of(" :") != std::string::npos) throw bad();
          loss.channels.insert(channel);
        }
        if (text.back() == ',') throw bad();
      }
    }
  } catch (const std::logic_error&) {
    throw bad();
  }
  if (!(loss.rate >= 0.0 && loss.rate <= 1.0)) throw bad();
  return loss;
}

LcmNode::LcmNode(std::string name, const std::string& url)
    : name_(std::move(name)),
      log_(openLog(url)),
      loss_(parseTestLoss(std::getenv("MARBLEBOT_TEST_LOSS"))),
      // Each node its own stream of the one seed, so two nodes do not lose the same ticks.
      loss_rng_(streamSeed(loss_.seed, nameHash(name_))) {
  const std::string lcm_url = log_ ? std::string("memq://") : withReceiveBuffer(url);
  udpm_port_ = udpmPort(lcm_url);
  // MARBLEBOT_LCM_FILTER=0 keeps every datagram (to measure what the filter saves).
  const char* filter = std::getenv("MARBLEBOT_LCM_FILTER");
  filter_allowed_ = filter == nullptr || std::string(filter) != "0";
  const std::set<int> before = udpm_port_ > 0 ? udpSocketsOnPort(udpm_port_) : std::set<int>{};
  lcm_ = std::make_unique<lcm::LCM>(lcm_url);
  if (!lcm_->good()) throw LcmUnavailable(unavailableMessage(url));
  findReceiveSocket(before);
  updateChannelFilter("");  // subscribed to nothing yet: nothing is let in
  installStopHandlers();
  next_heartbeat_ = std::chrono::steady_clock::now();
  if (loss_.rate > 0.0) {
    std::string on;
    for (const std::string& c : loss_.channels) on += (on.empty() ? " on " : ", ") + c;
    logWarn("MARBLEBOT_TEST_LOSS: dropping ", loss_.rate * 100.0, " % of received messages", on,
            " (fault-injection test)");
  }
}

bool LcmNode::loseForTest(const std::string& channel) {
  if (loss_.rate <= 0.0) return false;
  if (!loss_.channels.empty() && loss_.channels.count(channel) == 0) return false;
  if (uniform01(loss_rng_) >= loss_.rate) return false;
  ++counters_.test_lost;
  return true;
}

void LcmNode::watchSim(double silence_s) {
  sim_silence_s_ = silence_s;
  const auto heard = [this] {
    sim_last_heard_ = Clock::now();
    sim_heard_ = true;
    if (!sim_silent_) return;
    sim_silent_ = false;
    state_ = state_before_silence_;
    logInfo("marblebot-sim is back");
  };
  // Raw, so these bookkeeping subscriptions do not count as the node's inputs. POSE_TRUTH
  // too: the sim publishes it every tick, in every mode, and a node that starts after the
  // sim's last 1 Hz beat would otherwise not know of a sim that ran a few lockstep seconds
  // and died before its next beat (seen in integration.fault_sim_lost under load).
  subscribeRaw("SIM_STATUS", [heard](const lcm::ReceiveBuffer*) { heard(); });
  subscribeRaw("POSE_TRUTH", [heard](const lcm::ReceiveBuffer*) { heard(); });
  subscribeRaw("HEARTBEAT", [heard](const lcm::ReceiveBuffer* buffer) {
    heartbeat_t beat;
    if (beat.decode(buffer->data, 0, buffer->data_size) >= 0 && beat.node == "marblebot-sim" &&
        beat.state != "stopping") {
      heard();
    }
  });
}

// Liveness, so wall time: the simulator sends HEARTBEAT and SIM_STATUS at 1 Hz of wall
// time in every mode, also while lockstep waits.
void LcmNode::checkSim() {
  if (sim_silence_s_ < 0 || !sim_heard_ || sim_silent_) return;
  if (msSince(sim_last_heard_) < sim_silence_s_ * 1e3) return;
  sim_silent_ = true;
  state_before_silence_ = state_;
  state_ = "waiting_for_sim";
  logWarn("no HEARTBEAT or SIM_STATUS from marblebot-sim for ", sim_silence_s_,
          " s of wall time: waiting for it");
  publishHeartbeat();
}

LcmNode::~LcmNode() = default;

// liblcm is C: an exception unwinding through lcm_handle() is undefined behaviour and
// would leave its dispatch state half done. Every handler's exception stops here.
void LcmNode::trampoline(const lcm::ReceiveBuffer* buffer, const std::string& channel,
                         Subscription* subscription) {
  if (subscription->node->loseForTest(channel)) return;
  try {
    subscription->node->timeWork([&] { subscription->handler(buffer); });
  } catch (const std::exception& e) {
    subscription->node->noteHandlerError(channel, e.what());
  } catch (...) {
    subscription->node->noteHandlerError(channel, "unknown exception");
  }
}

// liblcm opens its receive socket at the self-test or the first subscription; it is the
// one UDP socket on the bus's port that was not there before.
void LcmNode::findReceiveSocket(const std::set<int>& before) {
  if (udpm_port_ <= 0 || recv_fd_ >= 0) return;
  int found = -1, count = 0;
  for (const int fd : udpSocketsOnPort(udpm_port_)) {
    if (!before.count(fd)) found = fd, ++count;
  }
  if (count == 1) recv_fd_ = found;
}

// Before liblcm subscribes `channel` (empty: none new), so that none of its messages is
// dropped once it is subscribed.
void LcmNode::updateChannelFilter(const std::string& channel) {
  if (!channel.empty()) {
    if (!isPlainChannel(channel)) filter_allowed_ = false;
    if (carriesLargeMessages(channel)) needs_large_ = true;
    if (std::find(channels_.begin(), channels_.end(), channel) == channels_.end()) {
      channels_.push_back(channel);
    }
  }
  if (recv_fd_ < 0) return;
  if (!filter_allowed_) {
    if (filter_on_ && removeLcmFilter(recv_fd_)) filter_on_ = false;
    return;
  }
  filter_on_ = keepOnlyLcmChannels(recv_fd_, channels_, needs_large_);
  if (!filter_on_) removeLcmFilter(recv_fd_);
}

long LcmNode::kernelDrops() const { return recv_fd_ < 0 ? -1 : socketDrops(recv_fd_); }

void LcmNode::subscribeRaw(const std::string& channel, RawHandler handler) {
  handlers_.push_back(std::make_unique<Subscription>(Subscription{this, std::move(handler)}));
  const std::set<int> before =
      udpm_port_ > 0 && recv_fd_ < 0 ? udpSocketsOnPort(udpm_port_) : std::set<int>{};
  updateChannelFilter(channel);
  lcm::Subscription* subscription =
      lcm_->subscribeFunction(channel, &LcmNode::trampoline, handlers_.back().get());
  if (recv_fd_ < 0) {
    findReceiveSocket(before);
    updateChannelFilter("");
  }
  // LCM drops a subscription's messages silently beyond 30 waiting. A node that is behind
  // should see them, answer the newest and count the rest (realtime), and a burst should
  // not vanish: kQueueCapacity.
  if (subscription != nullptr) subscription->setQueueCapacity(kQueueCapacity);
}

bool LcmNode::stopRequested() { return g_stop.load(); }
void LcmNode::requestStop() { g_stop.store(true); }

void LcmNode::noteDecodeError(const std::string& channel) {
  ++counters_.decode_errors;
  // The first few are worth a line each; after that the HEARTBEAT count tells the story.
  decode_log_.warn("channel ", channel, ": message does not decode, dropped");
}

void LcmNode::noteHandlerError(const std::string& channel, const char* what) {
  ++counters_.dropped;
  handler_log_.warn("channel ", channel, ": handler failed (", what, "), message dropped");
}

void LcmNode::publishHeartbeat() {
  heartbeat_t beat;
  beat.utime = sim_utime_;
  beat.node = name_;
  beat.state = state_;
  beat.last_tick = last_tick_;
  beat.messages_in = counters_.messages_in;
  beat.decode_errors = counters_.decode_errors;
  beat.dropped = counters_.dropped;
  beat.answered = ledger_.answered();
  beat.skipped = ledger_.skipped();
  beat.late = ledger_.late();
  beat.compute_p50_ms = timing_.tick_compute.quantile(0.5);
  beat.compute_p99_ms = timing_.tick_compute.quantile(0.99);
  beat.compute_ms = timing_.compute_ms;
  beat.decode_ms = timing_.decode_ms;
  beat.encode_ms = timing_.encode_ms;
  beat.send_ms = timing_.send_ms;
  ++published_["HEARTBEAT"];
  lcm_->publish("HEARTBEAT", &beat);
}

// Liveness is paced by the wall clock on purpose: it is not a decision of the node's
// logic, and in lockstep it must keep flowing while simulation time stands still.
void LcmNode::heartbeatIfDue() {
  checkSim();
  const auto now = std::chrono::steady_clock::now();
  if (now < next_heartbeat_) return;
  publishHeartbeat();
  next_heartbeat_ = now + std::chrono::seconds(1);
}

// A log: what the node published in answer is handled first (as the network would deliver
// it), then the next recorded event; no waiting, the log's end ends the loop.
bool LcmNode::spinLogOnce() {
  if (lcm_->handleTimeout(0) > 0) return !stopRequested();
  if (!log_->feedNext(*lcm_)) return false;
  if (lcm_->handleTimeout(0) < 0) throw std::runtime_error("LCM handle failed on the log");
  heartbeatIfDue();
  return !stopRequested();
}

bool LcmNode::spinOnce(int timeout_ms) {
  heartbeatIfDue();
  if (stopRequested()) return false;
  if (log_) return spinLogOnce();
  const auto until_beat = std::chrono::duration_cast<std::chrono::milliseconds>(
      next_heartbeat_ - std::chrono::steady_clock::now());
  const int wait = std::max(0, std::min<int>(timeout_ms, static_cast<int>(until_beat.count())));
  if (lcm_->handleTimeout(wait) < 0) {
    // A signal interrupting the wait is how a stop arrives; anything else is a failure.
    if (errno == EINTR || stopRequested()) return !stopRequested();
    throw std::runtime_error(std::string("LCM handle failed: ") + std::strerror(errno));
  }
  heartbeatIfDue();
  return !stopRequested();
}

void LcmNode::endTick() {
  if (cpu_at_first_tick_ms_ < 0) {
    const auto [user, system] = cpuMs();
    cpu_at_first_tick_ms_ = user + system;
  }
  timing_.endTick();
}

int LcmNode::drain() {
  int n = 0;
  while (lcm_->handleTimeout(0) > 0) ++n;
  return n;
}

std::string LcmNode::summaryJson() const {
  nlohmann::json streams = nlohmann::json::object();
  for (const auto& [name, s] : ledger_.streams()) {
    streams[name] = {{"received", s.received},
                     {"answered", s.answered},
                     {"late", s.late},
                     {"skipped", s.skippedTotal()},
                     {"skipped_by_reason", s.skipped}};
  }
  const DurationSamples& ticks = timing_.tick_compute;
  // The process's CPU time, every thread: LCM's receive thread copies every packet of the
  // multicast group (230 KB camera frames included) whether the node subscribes or not.
  // cpu_ticks: since the first tick closed, so without the start (a planner's room graph).
  const auto [user, system] = cpuMs();
  const nlohmann::json summary{
      {"node", name_},
      {"messages_in", counters_.messages_in},
      {"decode_errors", counters_.decode_errors},
      {"dropped", counters_.dropped},
      {"test_lost", counters_.test_lost},
      {"kernel_drops", kernelDrops()},
      {"kernel_filter",
       filter_on_ ? (dropsLargeMessages() ? "channels, no fragments" : "channels") : "off"},
      {"published", published_},
      {"answered", ledger_.answered()},
      {"skipped", ledger_.skipped()},
      {"late", ledger_.late()},
      {"inputs", streams},
      {"timing_ms",
       {{"ticks", ticks.count()},
        {"compute_per_tick",
         {{"mean", ticks.mean()},
          {"p50", ticks.quantile(0.5)},
          {"p99", ticks.quantile(0.99)},
          {"max", ticks.quantile(1.0)}}},
        {"compute", timing_.compute_ms},
        {"decode", timing_.decode_ms},
        {"encode", timing_.encode_ms},
        {"send", timing_.send_ms},
        {"cpu_user", user},
        {"cpu_system", system},
        {"cpu_ticks", cpu_at_first_tick_ms_ < 0 ? 0.0 : user + system - cpu_at_first_tick_ms_}}}};
  return summary.dump();
}

void LcmNode::spin() {
  while (spinOnce(100)) {
  }
}

}  // namespace marblebot
