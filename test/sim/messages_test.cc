// The simulator's state as LCM messages (sim/messages.cc): every field the node publishes
// carries the simulator's value, in the units and frame the message promises, and the
// messages survive an LCM encode/decode unchanged.
#include "sim/messages.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "sim/simulator.h"
#include "test/sim/sim_fixture.h"

namespace marblebot::sim {
namespace {

using marblebot::testing::SimWorldTest;

template <typename Message>
Message roundTrip(const Message& m) {
  std::vector<std::uint8_t> buffer(static_cast<std::size_t>(m.getEncodedSize()));
  EXPECT_EQ(m.encode(buffer.data(), 0, static_cast<int>(buffer.size())),
            static_cast<int>(buffer.size()));
  Message out;
  EXPECT_EQ(out.decode(buffer.data(), 0, static_cast<int>(buffer.size())),
            static_cast<int>(buffer.size()));
  return out;
}

class SimMessages : public SimWorldTest {
 protected:
  // A simulator some ticks in, so time, tick and pose are not all zero.
  std::unique_ptr<Simulator> runningSim() {
    SimConfig config = quietConfig();
    config.lidar.mount_x = 0.25;
    config.lidar.mount_height = 0.45;
    auto sim = std::make_unique<Simulator>(openWorld(), config, 3);
    for (int k = 0; k < 7; ++k) {
      sim->command({0.5, 0.2});
      sim->advanceTick();
    }
    return sim;
  }
};

TEST_F(SimMessages, ScanCarriesTheLidarGeometryTimeAndRanges) {
  const auto running = runningSim();
  const Simulator& sim = *running;
  const LidarConfig& c = sim.config().lidar;
  const std::vector<float> ranges{1.5f, 2.25f, std::numeric_limits<float>::infinity()};
  const laser_scan_t m = roundTrip(toScanMessage(sim, ranges));
  EXPECT_EQ(m.utime, sim.utime());
  EXPECT_GT(m.utime, 0);
  EXPECT_EQ(m.tick, 7);
  EXPECT_FLOAT_EQ(m.angle_min, static_cast<float>(c.angle_min));
  EXPECT_FLOAT_EQ(m.angle_increment, static_cast<float>(c.angleIncrement()));
  EXPECT_FLOAT_EQ(m.range_min, 0.08f);
  EXPECT_FLOAT_EQ(m.range_max, 10.0f);
  EXPECT_FLOAT_EQ(m.mount_x, 0.25f);
  EXPECT_FLOAT_EQ(m.mount_y, 0.0f);
  EXPECT_FLOAT_EQ(m.mount_height, 0.45f);
  EXPECT_EQ(m.nranges, 3);
  EXPECT_EQ(m.ranges, ranges);
}

TEST_F(SimMessages, ImageCarriesTheIntrinsicsMountAndPixels) {
  const auto running = runningSim();
  const Simulator& sim = *running;
  const CameraConfig& c = sim.config().camera;
  RgbImage image;
  image.width = 4;
  image.height = 2;
  image.rgb.assign(3 * 4 * 2, 0);
  for (std::size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = static_cast<std::uint8_t>(i);
  const image_t m = roundTrip(toImageMessage(sim, image));
  EXPECT_EQ(m.utime, sim.utime());
  EXPECT_EQ(m.tick, 7);
  EXPECT_EQ(m.width, 4);
  EXPECT_EQ(m.height, 2);
  EXPECT_EQ(m.row_stride, 12);
  EXPECT_EQ(m.pixel_format, image_t::PIXEL_FORMAT_RGB8);
  EXPECT_FLOAT_EQ(m.fx, static_cast<float>(c.fx()));
  EXPECT_FLOAT_EQ(m.fy, static_cast<float>(c.fy()));
  EXPECT_FLOAT_EQ(m.cx, 160.0f);  // the configured camera's 320 × 240, not the image's
  EXPECT_FLOAT_EQ(m.cy, 120.0f);
  EXPECT_FLOAT_EQ(m.mount_x, static_cast<float>(c.mount_x));
  EXPECT_FLOAT_EQ(m.mount_height, static_cast<float>(c.mount_height));
  EXPECT_EQ(m.size, 24);
  EXPECT_EQ(m.data, image.rgb);
}

TEST_F(SimMessages, PoseIsWrappedAndCarriesTheTwist) {
  const auto running = runningSim();
  const Simulator& sim = *running;
  const pose2d_t m =
      roundTrip(toPoseMessage(sim, Pose2D{1.5, -2.5, 3 * std::numbers::pi / 2}, Twist{0.4, -0.3}));
  EXPECT_EQ(m.utime, sim.utime());
  EXPECT_EQ(m.tick, 7);
  EXPECT_EQ(m.x, 1.5);
  EXPECT_EQ(m.y, -2.5);
  EXPECT_NEAR(m.theta, -std::numbers::pi / 2, 1e-12) << "heading in (-pi, pi]";
  EXPECT_EQ(m.v, 0.4);
  EXPECT_EQ(m.omega, -0.3);
}

TEST(SimMessagesEvent, EventCopiesEveryField) {
  MarbleEvent e;
  e.utime = 123456;
  e.id = 4;
  e.position = Vec2(2.5, -1.25);
  e.room = 3;
  e.collected = true;
  e.remaining = 6;
  e.total = 10;
  const marble_event_t m = roundTrip(toEventMessage(e));
  EXPECT_EQ(m.utime, 123456);
  EXPECT_EQ(m.id, 4);
  EXPECT_EQ(m.x, 2.5);
  EXPECT_EQ(m.y, -1.25);
  EXPECT_EQ(m.room, 3);
  EXPECT_TRUE(m.collected);
  EXPECT_EQ(m.remaining, 6);
  EXPECT_EQ(m.total, 10);
  e.collected = false;
  EXPECT_FALSE(toEventMessage(e).collected);
}

TEST_F(SimMessages, StatusCountsMarblesCollisionsAndRejects) {
  Simulator sim(openWorld(), quietConfig(), 3);
  sim.resetWithMarbles({{0, Vec2{3.0, 0.0}, 0.5}, {1, Vec2{-3.0, 3.0}, 0.5}});
  EXPECT_FALSE(sim.command({std::nan(""), 0.0}));
  sim.advanceTick();
  const sim_status_t m = roundTrip(toStatusMessage(sim, "lockstep", true, 2.5));
  EXPECT_EQ(m.utime, sim.utime());
  EXPECT_EQ(m.tick, 1);
  EXPECT_EQ(m.mode, "lockstep");
  EXPECT_TRUE(m.paused);
  EXPECT_EQ(m.real_time_factor, 2.5);
  EXPECT_EQ(m.marbles_total, 2);
  EXPECT_EQ(m.marbles_remaining, 2);
  EXPECT_EQ(m.wall_collisions, 0);
  EXPECT_EQ(m.rejected_commands, 1);
  EXPECT_FALSE(toStatusMessage(sim, "free", false, 1.0).paused);
}

}  // namespace
}  // namespace marblebot::sim
