// What marblebot-bus-fuzz sends: bad input of four kinds for any channel of DESIGN.md's
// table. Pure (bytes from a seeded generator), so the property the tool relies on, that no
// message it makes decodes as its channel's type, is unit tested
// (test/tools/bus_fuzz_test.cc): the stack must count every one as a decode error and must
// never act on one.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace marblebot::bus_fuzz {

enum class Kind {
  kRandom,            // random bytes, 0..600 of them
  kTruncated,         // a valid message of the channel's type, cut short
  kWrongFingerprint,  // a valid message of the channel's type with its fingerprint altered
  kOtherType,         // a valid message of another type
};
inline constexpr int kKinds = 4;
const char* kindName(Kind kind);

// The message types of the bus, one per lcmtypes/ struct that is sent on a channel.
enum class Type {
  kLaserScan,
  kImage,
  kPose,
  kDrive,
  kLineList,
  kMarbleList,
  kOccupancyGrid,
  kMarbleEvent,
  kNavGoal,
  kPath,
  kRoomPlan,
  kMissionStatus,
  kSimStatus,
  kSimControl,
  kHeartbeat,
};
inline constexpr int kTypes = 15;

struct Channel {
  std::string name;
  Type type;
};
// DESIGN.md's channel table, in its order.
const std::vector<Channel>& channels();

// The channels each node subscribes to, by node name (with the nodes' default options):
// what its HEARTBEAT's decode_errors must count.
const std::vector<std::string>& listenedChannels(const std::string& node);

// One message of `kind` for a channel of `type`.
std::vector<std::uint8_t> makeGarbage(Type type, Kind kind, std::mt19937_64& rng);

// A valid encoded message of `type` with random field values and short arrays.
std::vector<std::uint8_t> validMessage(Type type, std::mt19937_64& rng);

// True when `bytes` decode as `type` (makeGarbage must never return such bytes).
bool decodesAs(Type type, const std::vector<std::uint8_t>& bytes);

}  // namespace marblebot::bus_fuzz
