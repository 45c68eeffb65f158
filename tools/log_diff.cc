// marblebot-log-diff: compares two LCM logs channel by channel (tools/replay --rerun uses
// it on the recording and the rerun): per channel the messages in order, byte for byte;
// it says how many each log holds, whether they are identical, and where they first
// differ (message number and its simulation time). Exit 0 when every channel named is
// identical, 1 when one differs, 2 on bad input.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <lcm/lcm-cpp.hpp>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "common/cli.h"
#include "common/input_error.h"

namespace {

using namespace marblebot;
using Bytes = std::vector<std::uint8_t>;

std::map<std::string, std::vector<Bytes>> readChannels(const std::string& path,
                                                       const std::vector<std::string>& channels) {
  lcm::LogFile log(path, "r");
  if (!log.good()) throw InputError(path, "", "cannot open the LCM log");
  std::map<std::string, std::vector<Bytes>> out;
  for (const std::string& c : channels) out[c];
  while (const lcm::LogEvent* e = log.readNextEvent()) {
    auto it = out.find(e->channel);
    if (it == out.end()) continue;
    const auto* data = static_cast<const std::uint8_t*>(e->data);
    it->second.emplace_back(data, data + e->datalen);
  }
  return out;
}

// Every marblebot message starts with its 8-byte fingerprint, then int64 utime (big-endian).
std::string simTime(const Bytes& m) {
  if (m.size() < 16) return "?";
  std::int64_t utime = 0;
  for (int i = 8; i < 16; ++i) utime = (utime << 8) | m[i];
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << static_cast<double>(utime) * 1e-6 << " s";
  return s.str();
}

// One report line for a channel; true when identical.
bool compare(const std::string& channel, const std::vector<Bytes>& a, const std::vector<Bytes>& b,
             const std::string& name_a, const std::string& name_b) {
  const std::size_t n = std::min(a.size(), b.size());
  std::size_t first = n, differing = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (a[i] != b[i]) {
      if (first == n) first = i;
      ++differing;
    }
  }
  std::cout << channel << ": " << a.size() << " " << name_a << ", " << b.size() << " " << name_b;
  if (first == n && a.size() == b.size()) {
    std::cout << ": identical\n";
    return true;
  }
  if (first < n) {
    std::cout << ": DIFFER from message " << first << " (" << name_a << " at " << simTime(a[first])
              << ", " << name_b << " at " << simTime(b[first]) << "), " << differing << " of " << n
              << " compared differ";
  } else {
    std::cout << ": DIFFER: the first " << n << " are identical, then only one log goes on";
  }
  if (a.size() != b.size()) std::cout << "; counts differ";
  std::cout << "\n";
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Compare two LCM logs channel by channel (messages in order, byte for byte)."};
  std::string a_path, b_path, channels_arg;
  const std::string name_a = "recorded", name_b = "rerun";
  app.add_option("a", a_path, "the first log (the recording)")->required();
  app.add_option("b", b_path, "the second log (the rerun)")->required();
  app.add_option("--channels", channels_arg, "comma list of channels to compare")->required();
  return runMain("marblebot-log-diff", app, argc, argv, [&] {
    std::vector<std::string> channels;
    std::stringstream in(channels_arg);
    for (std::string c; std::getline(in, c, ',');) {
      if (!c.empty()) channels.push_back(c);
    }
    if (channels.empty()) throw InputError("--channels", "", "no channel named");
    const auto a = readChannels(a_path, channels);
    const auto b = readChannels(b_path, channels);
    bool same = true;
    for (const std::string& c : channels)
      same = compare(c, a.at(c), b.at(c), name_a, name_b) && same;
    std::cout << (same ? "no difference" : "DIFFERENT") << " on " << channels.size()
              << " channels\n";
    return same ? kExitOk : kExitFailure;
  });
}
