// The log-backed transport of LcmNode: a URL `file://PATH[?out=OUT]` makes a node read the
// LCM log PATH instead of a network. The node runs on LCM's in-process queue (memq://) and
// this feed publishes the log's events into it one at a time, in their recorded order,
// each time the node's queue is empty: as fast as the node handles them, never skipping
// one, and the end of the log ends the node's loop. With `out=OUT` every message the node
// publishes is also written to the LCM log OUT, so a rerun can be compared with the
// recording (tools/replay --rerun). Like Drake's DrakeLcmLog beside DrakeLcm.
#pragma once

#include <lcm/lcm-cpp.hpp>
#include <memory>
#include <optional>
#include <string>

namespace marblebot {

struct LogUrl {
  std::string path;  // the log to read
  std::string out;   // where to record what the node publishes ("" = nowhere)
};

// The parts of a `file://` URL; nullopt for any other scheme. Throws InputError naming the
// parameter for an unknown or unsupported one (LCM's own mode=w, speed, ...).
std::optional<LogUrl> parseLogUrl(const std::string& url);

class LogFeed {
 public:
  // Throws InputError naming the file when PATH (or OUT) cannot be opened.
  explicit LogFeed(const LogUrl& url);
  // Publishes the next event of the log on `lcm`; false at the end of the log.
  bool feedNext(lcm::LCM& lcm);
  // Records one message the node published (a no-op without `out`).
  void record(const std::string& channel, const void* data, unsigned int size);
  long long eventsFed() const { return fed_; }

 private:
  std::string path_;
  std::unique_ptr<lcm::LogFile> in_;
  std::unique_ptr<lcm::LogFile> out_;
  long long fed_ = 0;
  long long recorded_ = 0;
  long long last_timestamp_ = 0;  // the recorded timestamp of the last event fed
};

}  // namespace marblebot
