// LcmNode over memq://: typed delivery, decode errors counted, HEARTBEAT with counters.
#include "common/lcm_node.h"

#include <gtest/gtest.h>

#include <marblebot/drive_command_t.hpp>
#include <marblebot/heartbeat_t.hpp>

#include "common/cli.h"

namespace marblebot {
namespace {

TEST(LcmNode, DeliversDecodedMessagesAndCountsGarbage) {
  LcmNode node("test-node", "memq://");
  std::vector<drive_command_t> got;
  std::vector<heartbeat_t> beats;
  node.subscribe<drive_command_t>("DRIVE", [&](const drive_command_t& m) { got.push_back(m); });
  node.subscribe<heartbeat_t>("HEARTBEAT", [&](const heartbeat_t& m) { beats.push_back(m); });

  drive_command_t cmd{};
  cmd.tick = 7;
  cmd.linear = 0.5;
  node.publish("DRIVE", cmd);
  const std::uint8_t garbage[5] = {1, 2, 3, 4, 5};
  node.lcm().publish("DRIVE", garbage, sizeof garbage);
  for (int i = 0; i < 2; ++i) ASSERT_TRUE(node.spinOnce(100));

  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].tick, 7);
  EXPECT_DOUBLE_EQ(got[0].linear, 0.5);
  EXPECT_EQ(node.counters().decode_errors, 1);

  node.countDropped();
  node.setLastTick(7);
  node.publishHeartbeat();
  // The first spinOnce already sent one heartbeat (due at start); handle what is queued.
  while (node.lcm().handleTimeout(0) > 0) {
  }
  ASSERT_FALSE(beats.empty());
  const heartbeat_t& last = beats.back();
  EXPECT_EQ(last.node, "test-node");
  EXPECT_EQ(last.last_tick, 7);
  EXPECT_EQ(last.decode_errors, 1);
  EXPECT_EQ(last.dropped, 1);
  EXPECT_GE(last.messages_in, 1);
}

TEST(LcmUrl, FlagThenEnvironmentThenDefault) {
  ::unsetenv("LCM_DEFAULT_URL");
  EXPECT_EQ(resolveLcmUrl(""), kDefaultLcmUrl);
  ::setenv("LCM_DEFAULT_URL", "udpm://239.255.76.67:7700?ttl=0", 1);
  EXPECT_EQ(resolveLcmUrl(""), "udpm://239.255.76.67:7700?ttl=0");
  EXPECT_EQ(resolveLcmUrl("memq://"), "memq://");
  ::unsetenv("LCM_DEFAULT_URL");
}

TEST(LcmUrl, UdpmGetsAReceiveBufferBigEnoughForACameraFrame) {
  EXPECT_EQ(withReceiveBuffer("udpm://239.255.76.67:7667?ttl=0"),
            "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304");
  EXPECT_EQ(withReceiveBuffer("udpm://239.255.76.67:7667"),
            "udpm://239.255.76.67:7667?recv_buf_size=4194304");
  EXPECT_EQ(withReceiveBuffer("udpm://239.255.76.67:7667?recv_buf_size=1000"),
            "udpm://239.255.76.67:7667?recv_buf_size=1000");
  EXPECT_EQ(withReceiveBuffer("memq://"), "memq://");
}

TEST(LcmNode, UnopenableUrlSaysWhy) {
  EXPECT_THROW(LcmNode("test-node", "nosuchprovider://"), LcmUnavailable);
}

}  // namespace
}  // namespace marblebot

namespace marblebot {
namespace {

// In-process runs use memq://; an idle bus must time out quietly, not fail.
TEST(LcmNode, IdleMemqBusTimesOut) {
  LcmNode node("test-node", "memq://");
  node.subscribe<drive_command_t>("DRIVE", [](const drive_command_t&) {});
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(node.spinOnce(5));
}

}  // namespace
}  // namespace marblebot
