// Every message type survives encode -> publish over memq:// -> decode, byte for byte.
#include <gtest/gtest.h>

#include <filesystem>
#include <lcm/lcm-cpp.hpp>
#include <limits>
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
#include <set>
#include <vector>

namespace marblebot {
namespace {

// ---- One sample of each type, every field away from its default. ----

heartbeat_t sample(heartbeat_t m) {
  m.utime = 123456789;
  m.node = "marblebot-test";
  m.state = "running";
  m.last_tick = 42;
  m.messages_in = 1000;
  m.decode_errors = 3;
  m.dropped = 2;
  return m;
}
laser_scan_t sample(laser_scan_t m) {
  m.utime = 100000;
  m.tick = 1;
  m.angle_min = -2.26889f;
  m.angle_increment = 0.0228f;
  m.range_min = 0.08f;
  m.range_max = 10.f;
  m.mount_x = 0.2f;
  m.mount_y = 0.f;
  m.mount_height = 0.4f;
  m.nranges = 200;
  for (int i = 0; i < 200; ++i)
    m.ranges.push_back(i % 7 == 0 ? std::numeric_limits<float>::infinity() : 0.1f * i);
  return m;
}
image_t sample(image_t m) {
  m.utime = 5;
  m.tick = 6;
  m.width = 4;
  m.height = 3;
  m.row_stride = 12;
  m.pixel_format = image_t::PIXEL_FORMAT_RGB8;
  m.fx = 277.f;
  m.fy = 277.f;
  m.cx = 2.f;
  m.cy = 1.5f;
  m.mount_x = 0.2f;
  m.mount_height = 0.35f;
  m.size = 36;
  for (int i = 0; i < 36; ++i) m.data.push_back(static_cast<uint8_t>(i * 7));
  return m;
}
pose2d_t sample(pose2d_t m) {
  m.utime = 7;
  m.tick = 8;
  m.x = 1.5;
  m.y = -2.5;
  m.theta = 0.3;
  m.v = 0.9;
  m.omega = -0.2;
  return m;
}
drive_command_t sample(drive_command_t m) {
  m.utime = 9;
  m.tick = 10;
  m.linear = 1.1;
  m.angular = -1.9;
  return m;
}
line_list_t sample(line_list_t m) {
  m.utime = 11;
  m.tick = 12;
  m.frame = line_list_t::FRAME_WORLD;
  m.algorithm = "incremental";
  m.nlines = 2;
  for (int i = 0; i < 2; ++i) {
    line_t l;
    l.r = 1 + i;
    l.alpha = 0.5 * i;
    l.x0 = 1;
    l.y0 = 2;
    l.x1 = 3;
    l.y1 = 4;
    l.npoints = 17 + i;
    l.rms = 0.004;
    m.lines.push_back(l);
  }
  return m;
}
marble_list_t sample(marble_list_t m) {
  m.utime = 13;
  m.tick = 14;
  m.nmarbles = 1;
  marble_t b;
  b.id = 3;
  b.x = 4;
  b.y = 5;
  b.range = 6;
  b.bearing = 0.7;
  b.radius = 0.5;
  b.confidence = 0.9;
  b.source = marble_t::SOURCE_FUSED;
  m.marbles.push_back(b);
  return m;
}
occupancy_grid_t sample(occupancy_grid_t m) {
  m.utime = 15;
  m.width = 3;
  m.height = 2;
  m.resolution = 0.1f;
  m.origin_x = -1;
  m.origin_y = -2;
  m.ncells = 6;
  m.cells = {-1, 0, 100, 50, 0, -1};
  return m;
}
marble_event_t sample(marble_event_t m) {
  m.utime = 16;
  m.id = 4;
  m.x = 1;
  m.y = 2;
  m.room = 12;
  m.collected = true;
  m.remaining = 19;
  m.total = 20;
  return m;
}
nav_goal_t sample(nav_goal_t m) {
  m.utime = 17;
  m.tick = 18;
  m.x = 3;
  m.y = 4;
  m.kind = nav_goal_t::KIND_MARBLE;
  m.target_id = 5;
  m.tolerance = 0.25;
  return m;
}
path_t sample(path_t m) {
  m.utime = 19;
  m.planner = "roadmap";
  m.npoints = 2;
  point2d_t a;
  a.x = 1;
  a.y = 2;
  point2d_t b;
  b.x = 3;
  b.y = 4;
  m.points = {a, b};
  return m;
}
room_plan_t sample(room_plan_t m) {
  m.utime = 20;
  m.policy = "q_learning";
  m.nrooms = 3;
  m.rooms = {3, 5, 4};
  m.expected_reward = 17.5;
  return m;
}
mission_status_t sample(mission_status_t m) {
  m.utime = 21;
  m.tick = 22;
  m.state = "searching";
  m.current_room = 3;
  m.nsearched = 2;
  m.rooms_searched = {1, 2};
  m.marbles_collected = 4;
  m.distance = 55.5;
  return m;
}
sim_status_t sample(sim_status_t m) {
  m.utime = 23;
  m.tick = 24;
  m.real_time_factor = 250;
  m.mode = "lockstep";
  m.paused = true;
  m.marbles_remaining = 7;
  m.marbles_total = 20;
  m.wall_collisions = 1;
  m.rejected_commands = 2;
  return m;
}
sim_control_t sample(sim_control_t m) {
  m.utime = 25;
  m.command = sim_control_t::COMMAND_RESET;
  m.has_seed = true;
  m.seed = 99;
  return m;
}
// line_t, marble_t and point2d_t travel inside the lists above.

template <class Msg>
std::vector<uint8_t> encode(const Msg& msg) {
  std::vector<uint8_t> bytes(msg.getEncodedSize());
  EXPECT_EQ(msg.encode(bytes.data(), 0, static_cast<int>(bytes.size())),
            static_cast<int>(bytes.size()));
  return bytes;
}

template <class Msg>
class RoundTrip : public ::testing::Test {};

using AllTypes =
    ::testing::Types<heartbeat_t, laser_scan_t, image_t, pose2d_t, drive_command_t, line_list_t,
                     marble_list_t, occupancy_grid_t, marble_event_t, nav_goal_t, path_t,
                     room_plan_t, mission_status_t, sim_status_t, sim_control_t>;
TYPED_TEST_SUITE(RoundTrip, AllTypes);

TYPED_TEST(RoundTrip, SurvivesPublishOverMemq) {
  const TypeParam sent = sample(TypeParam{});
  const std::vector<uint8_t> sent_bytes = encode(sent);
  ASSERT_GT(sent_bytes.size(), 8u);

  lcm::LCM lcm("memq://");
  ASSERT_TRUE(lcm.good());
  struct Inbox {
    std::vector<TypeParam> received;
    int decode_failures = 0;
  } inbox;
  lcm.subscribeFunction(
      "ROUND_TRIP",
      +[](const lcm::ReceiveBuffer* buffer, const std::string&, Inbox* box) {
        TypeParam msg;
        if (msg.decode(buffer->data, 0, buffer->data_size) < 0) {
          ++box->decode_failures;
          return;
        }
        box->received.push_back(msg);
      },
      &inbox);
  auto& received = inbox.received;
  const int& decode_failures = inbox.decode_failures;
  lcm.publish("ROUND_TRIP", &sent);
  ASSERT_GT(lcm.handleTimeout(1000), 0) << "memq:// delivered nothing";
  ASSERT_EQ(received.size(), 1u);
  EXPECT_EQ(decode_failures, 0);
  EXPECT_EQ(encode(received.front()), sent_bytes);
}

TYPED_TEST(RoundTrip, RejectsATruncatedMessage) {
  const std::vector<uint8_t> bytes = encode(sample(TypeParam{}));
  TypeParam msg;
  EXPECT_LT(msg.decode(bytes.data(), 0, static_cast<int>(bytes.size()) - 1), 0);
}

// LCM 1.3.1 decodes doubles through int64_t pointers; without -fno-strict-aliasing
// (set on marblebot::lcmtypes) GCC at -O2 keeps the zero of a value-initialised field.
TEST(MessageSet, DoublesDecodeIntoValueInitialisedMessages) {
  const std::vector<uint8_t> bytes = encode(sample(pose2d_t{}));
  pose2d_t got{};
  ASSERT_GT(got.decode(bytes.data(), 0, static_cast<int>(bytes.size())), 0);
  EXPECT_EQ(got.x, 1.5);
  EXPECT_EQ(got.y, -2.5);
  EXPECT_EQ(got.theta, 0.3);
}

TEST(MessageSet, EveryLcmFileIsCovered) {
  // Top-level types above plus the three that travel inside lists.
  const std::set<std::string> covered = {
      "heartbeat_t",      "laser_scan_t", "image_t",       "pose2d_t",  "drive_command_t",
      "line_list_t",      "line_t",       "marble_list_t", "marble_t",  "occupancy_grid_t",
      "marble_event_t",   "nav_goal_t",   "path_t",        "point2d_t", "room_plan_t",
      "mission_status_t", "sim_status_t", "sim_control_t"};
  std::set<std::string> files;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(MARBLEBOT_SOURCE_DIR) + "/lcmtypes")) {
    const std::string stem = entry.path().stem().string();
    if (entry.path().extension() == ".lcm")
      files.insert(stem.substr(std::string("marblebot_").size()));
  }
  EXPECT_EQ(files, covered) << "add a sample for each new type to round_trip_test.cc";
}

}  // namespace
}  // namespace marblebot
