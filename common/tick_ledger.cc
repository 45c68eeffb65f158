#include "common/tick_ledger.h"

namespace marblebot {

std::int64_t StreamCounts::skippedTotal() const {
  std::int64_t n = 0;
  for (const auto& [reason, count] : skipped) n += count;
  return n;
}

void TickLedger::received(const std::string& stream, std::int64_t tick, bool gaps) {
  StreamCounts& counts = streams_[stream];
  ++counts.received;
  Sequence& seq = sequences_[stream];
  if (seq.newest >= 0 && tick > seq.newest) {
    const std::int64_t step = tick - seq.newest;
    if (seq.stride == 0 || step < seq.stride) seq.stride = step;
    const std::int64_t missing = step / seq.stride - 1;
    if (missing > 0 && gaps) counts.skipped["lost"] += missing;
  }
  // A restart (tick below the newest) starts the sequence over; a repeat changes nothing.
  if (tick != seq.newest) seq.newest = tick;
}

void TickLedger::answered(const std::string& stream, std::int64_t tick) {
  StreamCounts& counts = streams_[stream];
  ++counts.answered;
  const auto it = sequences_.find(stream);
  if (it != sequences_.end() && tick < it->second.newest) ++counts.late;
}

void TickLedger::skipped(const std::string& stream, const std::string& reason, std::int64_t count) {
  streams_[stream].skipped[reason] += count;
}

std::int64_t TickLedger::answered() const {
  std::int64_t n = 0;
  for (const auto& [name, s] : streams_) n += s.answered;
  return n;
}

std::int64_t TickLedger::skipped() const {
  std::int64_t n = 0;
  for (const auto& [name, s] : streams_) n += s.skippedTotal();
  return n;
}

std::int64_t TickLedger::late() const {
  std::int64_t n = 0;
  for (const auto& [name, s] : streams_) n += s.late;
  return n;
}

std::string TickLedger::summary() const {
  std::string out;
  for (const auto& [name, s] : streams_) {
    if (!out.empty()) out += "; ";
    out += name + ": " + std::to_string(s.answered) + " answered, " + std::to_string(s.late) +
           " late, skipped ";
    if (s.skipped.empty()) out += "none";
    bool first = true;
    for (const auto& [reason, n] : s.skipped) {
      out += (first ? "" : " ") + reason + "=" + std::to_string(n);
      first = false;
    }
  }
  return out.empty() ? "nothing" : out;
}

}  // namespace marblebot
