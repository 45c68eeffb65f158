#include "common/lcm_log_feed.h"

#include <stdexcept>

#include "common/input_error.h"

namespace marblebot {

std::optional<LogUrl> parseLogUrl(const std::string& url) {
  const std::string scheme = "file://";
  if (url.rfind(scheme, 0) != 0) return std::nullopt;
  const std::string rest = url.substr(scheme.size());
  const auto query = rest.find('?');
  LogUrl parsed{rest.substr(0, query), ""};
  if (parsed.path.empty()) throw InputError(url, "", "no log file named");
  std::string params = query == std::string::npos ? "" : rest.substr(query + 1);
  while (!params.empty()) {
    const auto amp = params.find('&');
    const std::string param = params.substr(0, amp);
    params = amp == std::string::npos ? "" : params.substr(amp + 1);
    const auto eq = param.find('=');
    const std::string key = param.substr(0, eq);
    const std::string value = eq == std::string::npos ? "" : param.substr(eq + 1);
    if (key == "out" && !value.empty()) {
      parsed.out = value;
    } else if (key == "mode" && value == "r") {
      // LCM's own spelling of reading; the only mode a node's log transport has.
    } else {
      throw InputError(url, param, "not supported (a log URL takes out=FILE and mode=r)");
    }
  }
  return parsed;
}

LogFeed::LogFeed(const LogUrl& url)
    : path_(url.path), in_(std::make_unique<lcm::LogFile>(url.path, "r")) {
  if (!in_->good()) throw InputError(url.path, "", "cannot open the LCM log");
  if (!url.out.empty()) {
    out_ = std::make_unique<lcm::LogFile>(url.out, "w");
    if (!out_->good()) throw InputError(url.out, "", "cannot write an LCM log");
  }
}

bool LogFeed::feedNext(lcm::LCM& lcm) {
  const lcm::LogEvent* event = in_->readNextEvent();
  if (event == nullptr) return false;
  last_timestamp_ = event->timestamp;
  lcm.publish(event->channel, event->data, static_cast<unsigned int>(event->datalen));
  ++fed_;
  return true;
}

void LogFeed::record(const std::string& channel, const void* data, unsigned int size) {
  if (!out_) return;
  lcm::LogEvent event{};
  event.eventnum = recorded_++;
  // The timestamp of the input being answered: the rerun's log lines up with the recording.
  event.timestamp = last_timestamp_;
  event.channel = channel;
  event.datalen = static_cast<int32_t>(size);
  event.data = const_cast<void*>(data);  // LogFile::writeEvent only reads it
  if (out_->writeEvent(&event) != 0) throw std::runtime_error("cannot write a log event");
}

}  // namespace marblebot
