#include "common/lcm_datagram_filter.h"

#include <arpa/inet.h>
#include <dirent.h>
#include <linux/filter.h>
#include <linux/sock_diag.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/stat.h>

#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

namespace marblebot {
namespace {

// The magic of a fragment of an LCM message too big for one datagram ("LC03"); a whole
// message in one datagram starts with "LC02".
constexpr unsigned kLcmFragmentMagic = 0x4c433033;

bool isUdpSocket(int fd) {
  struct stat st {};
  if (fstat(fd, &st) != 0 || !S_ISSOCK(st.st_mode)) return false;
  int type = 0;
  socklen_t size = sizeof type;
  return getsockopt(fd, SOL_SOCKET, SO_TYPE, &type, &size) == 0 && type == SOCK_DGRAM;
}

int boundPort(int fd) {
  sockaddr_in addr{};
  socklen_t size = sizeof addr;
  if (getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &size) != 0) return -1;
  if (addr.sin_family != AF_INET) return -1;
  return ntohs(addr.sin_port);
}

}  // namespace

int udpmPort(const std::string& url) {
  const std::string scheme = "udpm://";
  if (url.rfind(scheme, 0) != 0) return -1;
  const std::string rest = url.substr(scheme.size(), url.find('?') - scheme.size());
  const auto colon = rest.find(':');
  if (colon == std::string::npos) return 7667;
  return std::atoi(rest.c_str() + colon + 1);
}

std::set<int> udpSocketsOnPort(int port) {
  std::set<int> fds;
  DIR* dir = opendir("/proc/self/fd");
  if (dir == nullptr) return fds;
  const int own = dirfd(dir);
  while (const dirent* entry = readdir(dir)) {
    if (!std::isdigit(static_cast<unsigned char>(entry->d_name[0]))) continue;
    const int fd = std::atoi(entry->d_name);
    if (fd != own && isUdpSocket(fd) && boundPort(fd) == port) fds.insert(fd);
  }
  closedir(dir);
  return fds;
}

bool carriesLargeMessages(const std::string& channel) {
  return channel == "CAMERA" || channel == "MAP";
}

bool isPlainChannel(const std::string& channel) {
  if (channel.empty()) return false;
  for (const char c : channel) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') return false;
  }
  return true;
}

bool removeLcmFilter(int fd) {
  int unused = 0;
  return setsockopt(fd, SOL_SOCKET, SO_DETACH_FILTER, &unused, sizeof unused) == 0;
}

long socketDrops(int fd) {
  std::uint32_t info[SK_MEMINFO_VARS] = {};
  socklen_t size = sizeof info;
  if (getsockopt(fd, SOL_SOCKET, SO_MEMINFO, info, &size) != 0) return -1;
  return static_cast<long>(info[SK_MEMINFO_DROPS]);
}

namespace {

// The filter program; jumps are relative, so each channel's block is built knowing where
// the next one starts.
class Program {
 public:
  std::size_t size() const { return code_.size(); }
  void stmt(std::uint16_t op, std::uint32_t k) { code_.push_back(BPF_STMT(op, k)); }
  void code(sock_filter instruction) { code_.push_back(instruction); }
  // Jumps to `fail` (an absolute index, later) unless A == k.
  void expect(std::uint32_t k, std::size_t fail) {
    code_.push_back(BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, k, 0, 0));
    fails_.push_back({code_.size() - 1, fail});
  }
  void expectAtLeast(std::uint32_t k, std::size_t fail) {
    code_.push_back(BPF_JUMP(BPF_JMP | BPF_JGE | BPF_K, k, 0, 0));
    fails_.push_back({code_.size() - 1, fail});
  }
  // Resolves the jumps; false when one is beyond the 8-bit reach of classic BPF.
  bool finish() {
    for (const auto& [at, target] : fails_) {
      const std::size_t offset = target - at - 1;
      if (target <= at || offset > 255) return false;
      code_[at].jf = static_cast<std::uint8_t>(offset);
    }
    return true;
  }
  sock_filter* data() { return code_.data(); }

 private:
  std::vector<sock_filter> code_;
  std::vector<std::pair<std::size_t, std::size_t>> fails_;
};

constexpr std::uint32_t kLcmWholeMagic = 0x4c433032;  // "LC02": a message in one datagram
constexpr std::uint32_t kUdpHeader = 8;               // a UDP socket's filter starts there
constexpr std::uint32_t kChannelAt = kUdpHeader + 8;  // after LC02's magic and sequence number

// Instructions of one channel's block: the length check, then its name and NUL in words,
// a half word and a byte.
std::size_t blockSize(const std::string& channel) {
  const std::size_t m = channel.size() + 1;
  return 2 + 2 * (m / 4 + (m % 4 >= 2 ? 1 : 0) + (m % 2)) + 1;
}

void emitChannel(Program& p, const std::string& channel, std::size_t next) {
  std::string name = channel;
  name.push_back('\0');
  const auto byte = [&](std::size_t i) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(name[i]));
  };
  p.stmt(BPF_LD | BPF_W | BPF_LEN, 0);
  p.expectAtLeast(kChannelAt + static_cast<std::uint32_t>(name.size()), next);
  std::size_t i = 0;
  for (; i + 4 <= name.size(); i += 4) {
    p.stmt(BPF_LD | BPF_W | BPF_ABS, kChannelAt + static_cast<std::uint32_t>(i));
    p.expect(byte(i) << 24 | byte(i + 1) << 16 | byte(i + 2) << 8 | byte(i + 3), next);
  }
  if (i + 2 <= name.size()) {
    p.stmt(BPF_LD | BPF_H | BPF_ABS, kChannelAt + static_cast<std::uint32_t>(i));
    p.expect(byte(i) << 8 | byte(i + 1), next);
    i += 2;
  }
  if (i < name.size()) {
    p.stmt(BPF_LD | BPF_B | BPF_ABS, kChannelAt + static_cast<std::uint32_t>(i));
    p.expect(byte(i), next);
  }
  p.stmt(BPF_RET | BPF_K, 0xffffffff);  // a subscribed channel: kept whole
}

}  // namespace

bool keepOnlyLcmChannels(int fd, const std::vector<std::string>& channels, bool keep_fragments) {
  constexpr std::uint32_t kKeep = 0xffffffff, kDrop = 0;
  Program p;
  // 0: the magic; 1: one datagram? on to the channels at 4; 2: a fragment? 3; else keep.
  p.stmt(BPF_LD | BPF_W | BPF_ABS, kUdpHeader);
  p.code(BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, kLcmWholeMagic, 3, 0));
  p.code(BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, kLcmFragmentMagic, 1, 0));
  p.stmt(BPF_RET | BPF_K, kKeep);                           // not LCM: liblcm counts it
  p.stmt(BPF_RET | BPF_K, keep_fragments ? kKeep : kDrop);  // 4: a fragment
  std::size_t next = p.size();
  for (const std::string& channel : channels) {
    next += blockSize(channel);
    emitChannel(p, channel, next);
  }
  p.stmt(BPF_RET | BPF_K, kDrop);  // a channel nobody here subscribes to
  if (p.size() != next + 1 || !p.finish() || p.size() > BPF_MAXINSNS) return false;
  const sock_fprog program{static_cast<unsigned short>(p.size()), p.data()};
  return setsockopt(fd, SOL_SOCKET, SO_ATTACH_FILTER, &program, sizeof program) == 0;
}

}  // namespace marblebot
