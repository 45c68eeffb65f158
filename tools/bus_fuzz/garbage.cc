#include "tools/bus_fuzz/garbage.h"

#include <map>
#include <marblebot/drive_command_t.hpp>
#include <marblebot/heartbeat_t.hpp>
#include <marblebot/image_t.hpp>
#include <marblebot/laser_scan_t.hpp>
#include <marblebot/line_list_t.hpp>
#include <marblebot/marble_event_t.hpp>
#include <marblebot/marble_list_t.hpp>
#include <marblebot/mission_status_t.hpp>
#include <marblebot/nav_goal_t.hpp>
#include <marblebot/occupancy_grid_t.hpp>
#include <marblebot/path_t.hpp>
#include <marblebot/pose2d_t.hpp>
#include <marblebot/room_plan_t.hpp>
#include <marblebot/sim_control_t.hpp>
#include <marblebot/sim_status_t.hpp>
#include <stdexcept>

#include "common/lcm_node.h"

namespace marblebot::bus_fuzz {
namespace {

template <class Msg>
std::vector<std::uint8_t> encode(const Msg& m) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(m.getEncodedSize()));
  if (m.encode(bytes.data(), 0, static_cast<int>(bytes.size())) < 0) {
    throw std::logic_error("bus_fuzz: cannot encode a sample message");
  }
  return bytes;
}

template <class Msg>
bool decodes(const std::vector<std::uint8_t>& bytes) {
  Msg m;
  return decodeMessage(bytes.data(), bytes.size(), m);
}

// Short arrays keep every message small: the tool tests decoding, not bandwidth.
int shortLength(std::mt19937_64& rng) { return static_cast<int>(rng() % 5); }
double value(std::mt19937_64& rng) { return static_cast<double>(rng() % 2001) / 100.0 - 10.0; }
std::string word(std::mt19937_64& rng) { return std::string(1 + rng() % 8, 'a' + rng() % 26); }

std::vector<std::uint8_t> sampleScan(std::mt19937_64& rng) {
  laser_scan_t m{};
  m.tick = static_cast<std::int64_t>(rng() % 1000);
  m.angle_increment = 0.01f;
  m.range_max = 10.0f;
  m.nranges = shortLength(rng);
  for (int i = 0; i < m.nranges; ++i) m.ranges.push_back(static_cast<float>(value(rng)));
  return encode(m);
}

std::vector<std::uint8_t> sampleImage(std::mt19937_64& rng) {
  image_t m{};
  m.width = 2;
  m.height = 1;
  m.row_stride = 6;
  m.pixel_format = image_t::PIXEL_FORMAT_RGB8;
  m.size = shortLength(rng) + 6;
  for (int i = 0; i < m.size; ++i) m.data.push_back(static_cast<std::uint8_t>(rng()));
  return encode(m);
}

std::vector<std::uint8_t> sampleLines(std::mt19937_64& rng) {
  line_list_t m{};
  m.algorithm = word(rng);
  m.nlines = shortLength(rng);
  m.lines.resize(static_cast<std::size_t>(m.nlines));
  for (line_t& l : m.lines) l.r = value(rng);
  return encode(m);
}

std::vector<std::uint8_t> sampleMarbles(std::mt19937_64& rng) {
  marble_list_t m{};
  m.nmarbles = shortLength(rng);
  m.marbles.resize(static_cast<std::size_t>(m.nmarbles));
  for (marble_t& x : m.marbles) x.x = value(rng);
  return encode(m);
}

std::vector<std::uint8_t> sampleGrid(std::mt19937_64& rng) {
  occupancy_grid_t m{};
  m.width = shortLength(rng);
  m.height = 1;
  m.resolution = 0.1f;
  m.ncells = m.width;
  m.cells.assign(static_cast<std::size_t>(m.ncells), 50);
  return encode(m);
}

std::vector<std::uint8_t> samplePath(std::mt19937_64& rng) {
  path_t m{};
  m.planner = word(rng);
  m.npoints = shortLength(rng);
  m.points.resize(static_cast<std::size_t>(m.npoints));
  for (point2d_t& p : m.points) p.x = value(rng);
  return encode(m);
}

std::vector<std::uint8_t> samplePlan(std::mt19937_64& rng) {
  room_plan_t m{};
  m.policy = word(rng);
  m.nrooms = shortLength(rng);
  for (int i = 0; i < m.nrooms; ++i) m.rooms.push_back(static_cast<int>(rng() % 20));
  return encode(m);
}

std::vector<std::uint8_t> sampleMission(std::mt19937_64& rng) {
  mission_status_t m{};
  m.state = word(rng);
  m.nsearched = shortLength(rng);
  for (int i = 0; i < m.nsearched; ++i) m.rooms_searched.push_back(static_cast<int>(rng() % 20));
  return encode(m);
}

std::vector<std::uint8_t> sampleFixed(Type type, std::mt19937_64& rng) {
  switch (type) {
    case Type::kPose: {
      pose2d_t m{};
      m.x = value(rng);
      m.y = value(rng);
      return encode(m);
    }
    case Type::kDrive: {
      drive_command_t m{};
      m.linear = value(rng);
      return encode(m);
    }
    case Type::kMarbleEvent: {
      marble_event_t m{};
      m.x = value(rng);
      m.collected = (rng() & 1) != 0;
      return encode(m);
    }
    case Type::kNavGoal: {
      nav_goal_t m{};
      m.x = value(rng);
      m.kind = static_cast<std::int8_t>(rng() % 4);
      return encode(m);
    }
    case Type::kSimStatus: {
      sim_status_t m{};
      m.mode = word(rng);
      return encode(m);
    }
    case Type::kSimControl: {
      sim_control_t m{};
      m.command = static_cast<std::int8_t>(rng() % 5);
      return encode(m);
    }
    case Type::kHeartbeat: {
      heartbeat_t m{};
      m.node = "marblebot-" + word(rng);
      m.state = word(rng);
      return encode(m);
    }
    default:
      throw std::logic_error("bus_fuzz: not a fixed-size type");
  }
}

}  // namespace

const char* kindName(Kind kind) {
  switch (kind) {
    case Kind::kRandom:
      return "random";
    case Kind::kTruncated:
      return "truncated";
    case Kind::kWrongFingerprint:
      return "wrong_fingerprint";
    case Kind::kOtherType:
      return "other_type";
  }
  return "?";
}

const std::vector<Channel>& channels() {
  static const std::vector<Channel> table = {
      {"SCAN", Type::kLaserScan},
      {"CAMERA", Type::kImage},
      {"ODOM", Type::kPose},
      {"POSE_TRUTH", Type::kPose},
      {"DRIVE", Type::kDrive},
      {"LINES", Type::kLineList},
      {"MARBLES_LIDAR", Type::kMarbleList},
      {"MARBLES_CAMERA", Type::kMarbleList},
      {"MARBLES", Type::kMarbleList},
      {"MAP", Type::kOccupancyGrid},
      {"MARBLE_EVENT", Type::kMarbleEvent},
      {"GOAL", Type::kNavGoal},
      {"PATH", Type::kPath},
      {"ROOM_PLAN", Type::kRoomPlan},
      {"MISSION", Type::kMissionStatus},
      {"SIM_STATUS", Type::kSimStatus},
      {"SIM_CONTROL", Type::kSimControl},
      {"HEARTBEAT", Type::kHeartbeat},
  };
  return table;
}

const std::vector<std::string>& listenedChannels(const std::string& node) {
  // Kept beside each node's subscribe() calls: sim/sim_node.cc, perception/perception_main.cc,
  // control/control_node.cc, planning/planner_main.cc, learning/learner_node.cc.
  static const std::map<std::string, std::vector<std::string>> table = {
      {"marblebot-sim", {"DRIVE", "SIM_CONTROL", "HEARTBEAT"}},
      {"marblebot-perception", {"POSE_TRUTH", "SCAN", "CAMERA", "MARBLE_EVENT"}},
      {"marblebot-control", {"SCAN", "POSE_TRUTH", "GOAL"}},
      {"marblebot-planner",
       {"POSE_TRUTH", "MARBLES", "MARBLE_EVENT", "ROOM_PLAN", "SCAN", "HEARTBEAT", "SIM_STATUS"}},
      {"marblebot-learner", {"HEARTBEAT", "MISSION", "MARBLE_EVENT", "SIM_STATUS"}},
  };
  static const std::vector<std::string> none;
  const auto it = table.find(node);
  return it == table.end() ? none : it->second;
}

std::vector<std::uint8_t> validMessage(Type type, std::mt19937_64& rng) {
  switch (type) {
    case Type::kLaserScan:
      return sampleScan(rng);
    case Type::kImage:
      return sampleImage(rng);
    case Type::kLineList:
      return sampleLines(rng);
    case Type::kMarbleList:
      return sampleMarbles(rng);
    case Type::kOccupancyGrid:
      return sampleGrid(rng);
    case Type::kPath:
      return samplePath(rng);
    case Type::kRoomPlan:
      return samplePlan(rng);
    case Type::kMissionStatus:
      return sampleMission(rng);
    default:
      return sampleFixed(type, rng);
  }
}

bool decodesAs(Type type, const std::vector<std::uint8_t>& bytes) {
  switch (type) {
    case Type::kLaserScan:
      return decodes<laser_scan_t>(bytes);
    case Type::kImage:
      return decodes<image_t>(bytes);
    case Type::kPose:
      return decodes<pose2d_t>(bytes);
    case Type::kDrive:
      return decodes<drive_command_t>(bytes);
    case Type::kLineList:
      return decodes<line_list_t>(bytes);
    case Type::kMarbleList:
      return decodes<marble_list_t>(bytes);
    case Type::kOccupancyGrid:
      return decodes<occupancy_grid_t>(bytes);
    case Type::kMarbleEvent:
      return decodes<marble_event_t>(bytes);
    case Type::kNavGoal:
      return decodes<nav_goal_t>(bytes);
    case Type::kPath:
      return decodes<path_t>(bytes);
    case Type::kRoomPlan:
      return decodes<room_plan_t>(bytes);
    case Type::kMissionStatus:
      return decodes<mission_status_t>(bytes);
    case Type::kSimStatus:
      return decodes<sim_status_t>(bytes);
    case Type::kSimControl:
      return decodes<sim_control_t>(bytes);
    case Type::kHeartbeat:
      return decodes<heartbeat_t>(bytes);
  }
  return false;
}

std::vector<std::uint8_t> makeGarbage(Type type, Kind kind, std::mt19937_64& rng) {
  switch (kind) {
    case Kind::kRandom: {
      std::vector<std::uint8_t> bytes(rng() % 601);
      for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
      // 8 random bytes match a fingerprint with odds of 2^-64; a hit is still never sent.
      if (decodesAs(type, bytes)) bytes.clear();
      return bytes;
    }
    case Kind::kTruncated: {
      std::vector<std::uint8_t> bytes = validMessage(type, rng);
      bytes.resize(rng() % bytes.size());  // strictly shorter: it cannot decode
      return bytes;
    }
    case Kind::kWrongFingerprint: {
      std::vector<std::uint8_t> bytes = validMessage(type, rng);
      bytes[rng() % 8] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
      return bytes;
    }
    case Kind::kOtherType: {
      const int other =
          (static_cast<int>(type) + 1 + static_cast<int>(rng() % (kTypes - 1))) % kTypes;
      return validMessage(static_cast<Type>(other), rng);
    }
  }
  return {};
}

}  // namespace marblebot::bus_fuzz
