// A message whose length fields lie (negative, or more elements than bytes left) fails to
// decode, without throwing and without allocating what it claims: cmake/LcmHarden.cmake
// adds the checks LCM 1.3.1's generated decoders lack. Real messages still decode.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <marblebot/heartbeat_t.hpp>
#include <marblebot/laser_scan_t.hpp>
#include <marblebot/marble_list_t.hpp>
#include <vector>

namespace marblebot {
namespace {

template <class Msg>
std::vector<std::uint8_t> encode(const Msg& m) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(m.getEncodedSize()));
  EXPECT_EQ(m.encode(bytes.data(), 0, static_cast<int>(bytes.size())),
            static_cast<int>(bytes.size()));
  return bytes;
}

// LCM integers are big-endian on the wire.
void putInt32(std::vector<std::uint8_t>& bytes, std::size_t at, std::int32_t value) {
  const auto u = static_cast<std::uint32_t>(value);
  for (int i = 0; i < 4; ++i) bytes.at(at + i) = static_cast<std::uint8_t>(u >> (24 - 8 * i));
}

// A scan with two ranges whose nranges field (the last 4 bytes before the floats) says n.
std::vector<std::uint8_t> scanClaiming(std::int32_t n) {
  laser_scan_t m{};
  m.nranges = 2;
  m.ranges = {1.0f, 2.0f};
  std::vector<std::uint8_t> bytes = encode(m);
  putInt32(bytes, bytes.size() - 2 * sizeof(float) - 4, n);
  return bytes;
}

TEST(HostileLengths, ArrayLengthBeyondTheBytesLeftIsRefusedBeforeAllocating) {
  // 50 M floats would be 200 MB; the message holds 8 bytes of them.
  const std::vector<std::uint8_t> bytes = scanClaiming(50'000'000);
  laser_scan_t m{};
  int result = 0;
  EXPECT_NO_THROW(result = m.decode(bytes.data(), 0, static_cast<int>(bytes.size())));
  EXPECT_LT(result, 0);
  EXPECT_LT(m.ranges.capacity(), 1000u);
}

TEST(HostileLengths, NegativeArrayLengthIsRefused) {
  for (std::int32_t n : {-1, std::numeric_limits<std::int32_t>::min()}) {
    const std::vector<std::uint8_t> bytes = scanClaiming(n);
    laser_scan_t m{};
    int result = 0;
    EXPECT_NO_THROW(result = m.decode(bytes.data(), 0, static_cast<int>(bytes.size()))) << n;
    EXPECT_LT(result, 0) << n;
  }
}

TEST(HostileLengths, StructArrayLengthBeyondTheBytesLeftIsRefused) {
  marble_list_t m{};
  std::vector<std::uint8_t> bytes = encode(m);  // nmarbles = 0 is the last field
  putInt32(bytes, bytes.size() - 4, std::numeric_limits<std::int32_t>::max());
  marble_list_t out{};
  int result = 0;
  EXPECT_NO_THROW(result = out.decode(bytes.data(), 0, static_cast<int>(bytes.size())));
  EXPECT_LT(result, 0);
  EXPECT_LT(out.marbles.capacity(), 1000u);
}

TEST(HostileLengths, StringLengthBelowOneIsRefused) {
  heartbeat_t m{};
  m.node = "marblebot-test";
  for (std::int32_t n : {0, -7}) {
    std::vector<std::uint8_t> bytes = encode(m);
    putInt32(bytes, 8 + 8, n);  // after the fingerprint and utime: the node's length
    heartbeat_t out{};
    int result = 0;
    EXPECT_NO_THROW(result = out.decode(bytes.data(), 0, static_cast<int>(bytes.size()))) << n;
    EXPECT_LT(result, 0) << n;
  }
}

TEST(HostileLengths, RealMessagesStillDecode) {
  for (std::int32_t n : {0, 1, 2}) {
    laser_scan_t m{};
    m.nranges = n;
    m.ranges.assign(static_cast<std::size_t>(n), 3.5f);
    const std::vector<std::uint8_t> bytes = encode(m);
    laser_scan_t out{};
    EXPECT_EQ(out.decode(bytes.data(), 0, static_cast<int>(bytes.size())),
              static_cast<int>(bytes.size()));
    EXPECT_EQ(out.ranges, m.ranges);
  }
  heartbeat_t beat{};  // empty strings: length 1, the '\0'
  const std::vector<std::uint8_t> bytes = encode(beat);
  heartbeat_t out{};
  EXPECT_EQ(out.decode(bytes.data(), 0, static_cast<int>(bytes.size())),
            static_cast<int>(bytes.size()));
}

}  // namespace
}  // namespace marblebot
