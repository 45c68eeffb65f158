// marblebot-log-diff: compares two LCM logs channel by channel (tools/replay --rerun uses
// it on the recording and the rerun): per channel the messages matched by simulation
// time, byte for byte; it says how many each log holds, whether they are identical, and
// where they first differ, how many differ and how many only one log holds; and whether
// the recording lost ticks (gaps in POSE_TRUTH). Exit 0 when every channel named is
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

// Every marblebot message starts with its 8-byte fingerprint, then int64 utime; the
// per-tick ones then int64 tick (big-endian, LCM's encoding).
std::int64_t int64At(const Bytes& m, std::size_t at) {
  if (m.size() < at + 8) return -1;
  std::int64_t v = 0;
  for (std::size_t i = at; i < at + 8; ++i) v = (v << 8) | m[i];
  return v;
}
std::int64_t simUtime(const Bytes& m) { return int64At(m, 8); }

std::string seconds(std::int64_t utime) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << static_cast<double>(utime) * 1e-6 << " s";
  return s.str();
}

// One report line for a channel; true when identical. Messages are matched by their
// simulation time (in order within one time), so a message one log lacks (lcm-logger
// drops bursts on a loaded machine) is counted as missing instead of shifting every
// later comparison.
bool compare(const std::string& channel, const std::vector<Bytes>& a, const std::vector<Bytes>& b) {
  std::map<std::int64_t, std::pair<std::vector<const Bytes*>, std::vector<const Bytes*>>> byTime;
  for (const Bytes& m : a) byTime[simUtime(m)].first.push_back(&m);
  for (const Bytes& m : b) byTime[simUtime(m)].second.push_back(&m);
  long same = 0, differ = 0, only_a = 0, only_b = 0;
  std::int64_t first = -1;
  for (const auto& [utime, pair] : byTime) {
    const auto& [in_a, in_b] = pair;
    const std::size_t n = std::min(in_a.size(), in_b.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (*in_a[i] == *in_b[i]) {
        ++same;
        continue;
      }
      ++differ;
      if (first < 0) first = utime;
    }
    only_a += static_cast<long>(in_a.size() - n);
    only_b += static_cast<long>(in_b.size() - n);
    if ((in_a.size() != n || in_b.size() != n) && first < 0) first = utime;
  }
  std::cout << channel << ": " << a.size() << " recorded, " << b.size() << " rerun";
  if (differ == 0 && only_a == 0 && only_b == 0) {
    std::cout << ": identical\n";
    return true;
  }
  std::cout << ": DIFFER from " << seconds(first) << ": " << differ << " of " << same + differ
            << " at the same time differ";
  if (only_a > 0) std::cout << ", " << only_a << " only recorded";
  if (only_b > 0) std::cout << ", " << only_b << " only rerun";
  std::cout << "\n";
  return false;
}

// Ticks missing from the recording's POSE_TRUTH (pose2d_t: utime, then tick): inputs
// the logger lost, after which a rerun cannot be expected to match.
void reportGaps(const std::string& path, const std::vector<Bytes>& poses) {
  long gaps = 0, missing = 0;
  std::int64_t first_gap = -1;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const std::int64_t step = int64At(poses[i], 16) - int64At(poses[i - 1], 16);
    if (step <= 1) continue;
    ++gaps;
    missing += step - 1;
    if (first_gap < 0) first_gap = simUtime(poses[i - 1]);
  }
  if (gaps == 0) return;
  std::cout << path << ": POSE_TRUTH lacks " << missing << " ticks in " << gaps
            << " gaps, the first after " << seconds(first_gap)
            << " (lost while recording): what follows a gap cannot be expected to match\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Compare two LCM logs channel by channel (messages in order, byte for byte)."};
  std::string a_path, b_path, channels_arg;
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
    std::vector<std::string> with_poses = channels;
    with_poses.push_back("POSE_TRUTH");
    const auto a = readChannels(a_path, with_poses);
    const auto b = readChannels(b_path, channels);
    reportGaps(a_path, a.at("POSE_TRUTH"));
    bool same = true;
    for (const std::string& c : channels) same = compare(c, a.at(c), b.at(c)) && same;
    std::cout << (same ? "no difference" : "DIFFERENT") << " on " << channels.size()
              << " channels\n";
    return same ? kExitOk : kExitFailure;
  });
}
