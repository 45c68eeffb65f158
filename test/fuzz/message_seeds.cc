// fuzz_message_seeds DIR: writes the seed inputs of the message-handler fuzz targets,
// DIR/<target>/seed-*, in forEachMessage's framing (fuzz_support.h): short, plausible runs
// of each node's inputs (a pose, a scan, a goal, ...) that pass the nodes' checks, so that
// the fuzzer starts past the fingerprints and the checks. Run once; the seeds are kept in
// test/fuzz/corpus/ (tools/fuzz --seeds rewrites them).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <marblebot/drive_command_t.hpp>
#include <marblebot/heartbeat_t.hpp>
#include <marblebot/image_t.hpp>
#include <marblebot/laser_scan_t.hpp>
#include <marblebot/marble_event_t.hpp>
#include <marblebot/marble_list_t.hpp>
#include <marblebot/mission_status_t.hpp>
#include <marblebot/nav_goal_t.hpp>
#include <marblebot/pose2d_t.hpp>
#include <marblebot/room_plan_t.hpp>
#include <marblebot/sim_control_t.hpp>
#include <marblebot/sim_status_t.hpp>
#include <utility>
#include <vector>

#include "test/support/messages.h"

namespace mb = marblebot;

namespace {

class Seed {
 public:
  template <class Msg>
  Seed& add(int channel, const Msg& m) {
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(m.getEncodedSize()));
    m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
    data_.push_back(static_cast<std::uint8_t>(channel));
    data_.push_back(static_cast<std::uint8_t>(bytes.size() & 0xff));
    data_.push_back(static_cast<std::uint8_t>(bytes.size() >> 8));
    data_.insert(data_.end(), bytes.begin(), bytes.end());
    return *this;
  }
  void write(const std::filesystem::path& file) const {
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary)
        .write(reinterpret_cast<const char*>(data_.data()),
               static_cast<std::streamsize>(data_.size()));
  }

 private:
  std::vector<std::uint8_t> data_;
};

mb::pose2d_t pose(std::int64_t tick, double x, double y) {
  return mb::test::poseMessage(tick, x, y, 0.3);
}

// The reference lidar's geometry over `beams` beams: a few beams see nothing (infinity), the
// others walls 1-4.6 m away.
mb::laser_scan_t scan(std::int64_t tick, int beams) {
  std::vector<float> ranges;
  for (int i = 0; i < beams; ++i) {
    ranges.push_back(i % 7 == 0 ? INFINITY : 1.0f + static_cast<float>(i % 13) * 0.3f);
  }
  return mb::test::scanMessage(tick, std::move(ranges));
}

mb::image_t frame(std::int64_t tick, int width, int height) {
  mb::image_t m{};
  m.utime = tick * mb::test::kTickUs;
  m.tick = tick;
  m.width = width;
  m.height = height;
  m.row_stride = 3 * width;
  m.pixel_format = mb::image_t::PIXEL_FORMAT_RGB8;
  m.fx = m.fy = static_cast<float>(width);
  m.cx = static_cast<float>(width) / 2;
  m.cy = static_cast<float>(height) / 2;
  m.mount_x = 0.2f;
  m.mount_height = 0.35f;
  m.size = m.row_stride * height;
  for (int i = 0; i < m.size; ++i) {
    const int px = i / 3, c = i % 3, col = px % width, row = px / width;
    const bool marble = std::hypot(col - width / 2.0, row - height / 2.0) < height / 4.0;
    m.data.push_back(static_cast<std::uint8_t>(marble ? (c == 2 ? 204 : 0) : 128));
  }
  return m;
}

mb::nav_goal_t goal(std::int64_t tick, std::int8_t kind) {
  mb::nav_goal_t m{};
  m.utime = tick * 100000;
  m.tick = tick;
  m.x = 0.0;
  m.y = 1.5;
  m.kind = kind;
  m.target_id = 1;
  m.tolerance = 0.3;
  return m;
}

mb::marble_list_t marbles(std::int64_t tick) {
  mb::marble_list_t m{};
  m.utime = tick * 100000;
  m.tick = tick;
  mb::marble_t x{};
  x.id = 0;
  x.x = -2.0;
  x.y = 1.0;
  x.radius = 0.5;
  x.confidence = 1.0;
  x.source = mb::marble_t::SOURCE_FUSED;
  m.marbles = {x};
  m.nmarbles = 1;
  return m;
}

mb::marble_event_t event() {
  mb::marble_event_t m{};
  m.utime = 500000;
  m.id = 0;
  m.x = -2.0;
  m.y = 1.0;
  m.room = 1;
  m.collected = true;
  m.remaining = 1;
  m.total = 2;
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_message_seeds DIR\n";
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  // control: SCAN 0, POSE_TRUTH 1, GOAL 2.
  Seed c;
  for (int t = 0; t < 3; ++t) c.add(1, pose(t, -4.0, 1.5)).add(2, goal(t, 1)).add(0, scan(t, 200));
  c.write(dir / "control_messages/seed-drive");
  Seed c2;
  c2.add(1, pose(0, -4.0, 1.5)).add(0, scan(0, 200)).add(2, goal(0, 3)).add(0, scan(1, 200));
  c2.write(dir / "control_messages/seed-marble");
  // perception: POSE_TRUTH 0, SCAN 1, CAMERA 2, MARBLE_EVENT 3 (20 beams, 16 x 12 frames).
  Seed p;
  for (int t = 0; t < 3; ++t)
    p.add(1, scan(t, 20)).add(2, frame(t, 16, 12)).add(0, pose(t, -4.0, 1.5));
  p.add(3, event());
  p.write(dir / "perception_messages/seed-run");
  // planner: POSE_TRUTH 0, MARBLES 1, MARBLE_EVENT 2, ROOM_PLAN 3, SCAN 4, SIM_STATUS 5.
  mb::room_plan_t plan{};
  plan.policy = "q_learning";
  plan.rooms = {2, 1};
  plan.nrooms = 2;
  Seed pl;
  pl.add(3, plan);
  for (int t = 0; t < 4; ++t) pl.add(1, marbles(t)).add(0, pose(t, -4.0 + 0.2 * t, 1.5));
  mb::sim_status_t status{};
  status.mode = "lockstep";
  status.marbles_total = 2;
  status.marbles_remaining = 0;  // the last event lost: the count ends the mission
  pl.add(2, event()).add(0, pose(5, -3.0, 1.5)).add(4, scan(5, 20)).add(5, status);
  pl.write(dir / "planner_messages/seed-run");
  // learner: HEARTBEAT 0, MISSION 1, MARBLE_EVENT 2.
  mb::heartbeat_t beat{};
  beat.node = "marblebot-planner";
  beat.state = "running";
  mb::mission_status_t mission{};
  mission.state = "searching";
  mission.utime = 1000000;
  Seed l;
  l.add(0, beat).add(1, mission).add(2, event());
  mission.state = "done";
  mission.utime = 2000000;
  l.add(1, mission);
  l.write(dir / "learner_messages/seed-run");
  // sim: DRIVE 0, SIM_CONTROL 1, HEARTBEAT 2.
  Seed s;
  for (int t = 0; t < 5; ++t) {
    mb::drive_command_t d{};
    d.tick = t;
    d.utime = t * 100000;
    d.linear = 0.5;
    d.angular = 0.2 * t;
    s.add(0, d);
  }
  mb::sim_control_t reset{};
  reset.command = mb::sim_control_t::COMMAND_RESET;
  reset.has_seed = true;
  reset.seed = 7;
  s.add(1, reset).add(2, beat);
  s.write(dir / "sim_messages/seed-run");
  std::cout << "fuzz_message_seeds: seeds written under " << dir << "\n";
  return 0;
}
