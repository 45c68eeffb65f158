// LcmNode over memq://: typed delivery, decode errors counted, handler exceptions caught
// and counted, HEARTBEAT with counters.
#include "common/lcm_node.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <marblebot/drive_command_t.hpp>
#include <marblebot/heartbeat_t.hpp>
#include <marblebot/pose2d_t.hpp>
#include <stdexcept>
#include <string>

#include "common/cli.h"
#include "common/lcm_datagram_filter.h"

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

int countLines(const std::string& text, const std::string& needle) {
  int n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1))
    ++n;
  return n;
}

// A handler's exception must not unwind through liblcm's C dispatch: it is caught, the
// message counted as dropped, the first three logged, and the node goes on delivering.
TEST(LcmNode, HandlerExceptionsAreCountedAsDroppedAndDoNotStopTheNode) {
  LcmNode node("test-node", "memq://");
  int typed_calls = 0, raw_calls = 0, later = 0;
  node.subscribe<drive_command_t>("DRIVE", [&](const drive_command_t& m) {
    ++typed_calls;
    if (m.tick >= 0) throw std::runtime_error("tick " + std::to_string(m.tick) + " rejected");
  });
  node.subscribeRaw("RAW", [&](const lcm::ReceiveBuffer*) {
    ++raw_calls;
    throw 42;  // not even a std::exception
  });
  node.subscribe<drive_command_t>("LATER", [&](const drive_command_t&) { ++later; });

  testing::internal::CaptureStderr();
  drive_command_t cmd{};
  for (int i = 0; i < 5; ++i) {
    cmd.tick = i;
    node.publish("DRIVE", cmd);
  }
  const std::uint8_t bytes[3] = {1, 2, 3};
  node.lcm().publish("RAW", bytes, sizeof bytes);
  node.publish("LATER", cmd);
  while (node.lcm().handleTimeout(0) > 0) {
  }
  const std::string log = testing::internal::GetCapturedStderr();

  EXPECT_EQ(typed_calls, 5);
  EXPECT_EQ(raw_calls, 1);
  EXPECT_EQ(later, 1);
  EXPECT_EQ(node.counters().dropped, 6);
  EXPECT_EQ(node.counters().decode_errors, 0);
  EXPECT_EQ(countLines(log, "handler failed"), 3) << log;
  EXPECT_EQ(countLines(log, "tick 0 rejected"), 1) << log;
  EXPECT_EQ(countLines(log, "tick 3 rejected"), 0) << log;
}

// A node that knew the sim only through its POSE_TRUTH (started after the sim's last 1 Hz
// beat, during a fast lockstep run) still notices when the sim falls silent.
TEST(LcmNode, ASimHeardOnlyThroughPoseTruthIsMissedWhenItFallsSilent) {
  LcmNode node("test-node", "memq://");
  std::vector<std::string> states;
  node.subscribe<heartbeat_t>("HEARTBEAT", [&](const heartbeat_t& m) {
    if (m.node == "test-node") states.push_back(m.state);
  });
  node.watchSim(0.05);
  node.publish("POSE_TRUTH", pose2d_t{});
  // Wall time must pass for the silence; bounded, and done as soon as the state says so.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (std::chrono::steady_clock::now() < deadline &&
         (states.empty() || states.back() != "waiting_for_sim"))
    node.spinOnce(10);
  ASSERT_FALSE(states.empty());
  EXPECT_EQ(states.back(), "waiting_for_sim");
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

// The ledger's totals and the timing go in HEARTBEAT and the exit summary.
TEST(LcmNode, HeartbeatAndSummaryCarryTheLedgerAndTheTiming) {
  LcmNode node("test-node", "memq://");
  std::vector<heartbeat_t> beats;
  int drives = 0;
  node.subscribe<heartbeat_t>("HEARTBEAT", [&](const heartbeat_t& m) { beats.push_back(m); });
  node.subscribe<drive_command_t>("DRIVE", [&](const drive_command_t& m) {
    ++drives;
    node.ledger().received("DRIVE", m.tick);
  });
  drive_command_t cmd{};
  for (int k : {0, 1, 2, 5}) {
    cmd.tick = k;
    node.publish("DRIVE", cmd);
  }
  for (int k = 10; k < 60; ++k) {
    cmd.tick = k;
    node.publish("BURST", cmd);
  }
  node.drain();
  EXPECT_EQ(drives, 4);
  node.ledger().answered("DRIVE", 5);
  node.ledger().skipped("DRIVE", "superseded", 3);
  node.endTick();
  node.publishHeartbeat();
  node.drain();
  ASSERT_FALSE(beats.empty());
  EXPECT_EQ(beats.back().answered, 1);
  EXPECT_EQ(beats.back().skipped, 5);  // lost 3, 4 + superseded 3
  EXPECT_EQ(beats.back().late, 0);
  EXPECT_GT(beats.back().send_ms, 0.0);
  const std::string summary = node.summaryJson();
  EXPECT_NE(summary.find("\"lost\":2"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"superseded\":3"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"ticks\":1"), std::string::npos) << summary;
}

}  // namespace
TEST(LcmNode, SummaryCountsWhatWasPublishedPerChannel) {
  LcmNode node("test-node", "memq://");
  drive_command_t cmd{};
  for (int i = 0; i < 3; ++i) node.publish("DRIVE", cmd);
  node.publishHeartbeat();
  EXPECT_EQ(node.published().at("DRIVE"), 3);
  EXPECT_EQ(node.published().at("HEARTBEAT"), 1);
  const std::string summary = node.summaryJson();
  EXPECT_NE(summary.find("\"published\":{\"DRIVE\":3,\"HEARTBEAT\":1}"), std::string::npos)
      << summary;
}

TEST(TestLoss, ParsesRateAndSeedAndRefusesNonsense) {
  EXPECT_EQ(parseTestLoss(nullptr).rate, 0.0);
  EXPECT_EQ(parseTestLoss("").rate, 0.0);
  EXPECT_DOUBLE_EQ(parseTestLoss("0.05").rate, 0.05);
  const TestLoss loss = parseTestLoss("0.05:13");
  EXPECT_DOUBLE_EQ(loss.rate, 0.05);
  EXPECT_EQ(loss.seed, 13u);
  EXPECT_TRUE(loss.channels.empty()) << "every channel";
  const TestLoss some = parseTestLoss("1:3:MARBLE_EVENT,SIM_STATUS");
  EXPECT_EQ(some.seed, 3u);
  EXPECT_EQ(some.channels, (std::set<std::string>{"MARBLE_EVENT", "SIM_STATUS"}));
  for (const char* bad :
       {"x", "1.5", "-0.1", "0.05:", "0.05:x", "0.05 ", "1:3:", "1:3:A,", "1:3:A,,B", "1:3:A B"}) {
    EXPECT_THROW(parseTestLoss(bad), std::invalid_argument) << bad;
  }
}

TEST(TestLoss, DropsAboutTheRateOfReceivedMessagesRepeatably) {
  const auto received = [] {
    setenv("MARBLEBOT_TEST_LOSS", "0.25:7", 1);
    LcmNode node("lossy-node", "memq://");
    unsetenv("MARBLEBOT_TEST_LOSS");
    std::vector<std::int64_t> ticks;
    node.subscribe<drive_command_t>("DRIVE",
                                    [&](const drive_command_t& m) { ticks.push_back(m.tick); });
    for (int i = 0; i < 400; ++i) {
      drive_command_t cmd{};
      cmd.tick = i;
      node.publish("DRIVE", cmd);
      node.drain();
    }
    EXPECT_EQ(node.counters().test_lost + static_cast<std::int64_t>(ticks.size()), 400);
    return ticks;
  };
  const auto a = received();
  EXPECT_GT(a.size(), 260u);  // 300 expected
  EXPECT_LT(a.size(), 340u);
  EXPECT_EQ(a, received()) << "the same seed loses the same messages";
}

TEST(TestLoss, OnlyTheChannelsListedLoseMessages) {
  setenv("MARBLEBOT_TEST_LOSS", "1:7:MARBLE_EVENT", 1);
  LcmNode node("lossy-node", "memq://");
  unsetenv("MARBLEBOT_TEST_LOSS");
  int drives = 0, events = 0;
  node.subscribe<drive_command_t>("DRIVE", [&](const drive_command_t&) { ++drives; });
  node.subscribe<drive_command_t>("MARBLE_EVENT", [&](const drive_command_t&) { ++events; });
  for (int i = 0; i < 20; ++i) {
    node.publish("DRIVE", drive_command_t{});
    node.publish("MARBLE_EVENT", drive_command_t{});
    node.drain();
  }
  EXPECT_EQ(drives, 20);
  EXPECT_EQ(events, 0);
  EXPECT_EQ(node.counters().test_lost, 20);
}

}  // namespace marblebot

namespace marblebot {
namespace {

// Which sockets and channels the kernel filter (common/lcm_datagram_filter.h) works on; the
// filter itself is tested on the real bus (integration.lcm_large_filter).
TEST(LcmDatagramFilter, PortsOfUrlsAndKindsOfChannels) {
  EXPECT_EQ(udpmPort("udpm://239.255.76.67:7700?ttl=0"), 7700);
  EXPECT_EQ(udpmPort("udpm://239.255.76.67:7701"), 7701);
  EXPECT_EQ(udpmPort("udpm://239.255.76.67?ttl=0"), 7667);
  EXPECT_EQ(udpmPort("udpm://"), 7667);
  EXPECT_EQ(udpmPort("memq://"), -1);
  EXPECT_EQ(udpmPort("file:///tmp/x.lcmlog"), -1);
  EXPECT_TRUE(carriesLargeMessages("CAMERA"));
  EXPECT_TRUE(carriesLargeMessages("MAP"));
  EXPECT_FALSE(carriesLargeMessages("SCAN"));
  EXPECT_TRUE(isPlainChannel("POSE_TRUTH"));
  EXPECT_TRUE(isPlainChannel("PROBE-2"));
  EXPECT_FALSE(isPlainChannel(".*"));
  EXPECT_FALSE(isPlainChannel("MARBLES_.*"));
  EXPECT_FALSE(isPlainChannel(""));
}

// A channel's block jumps past itself when the name does not match, and a classic BPF jump
// reaches 255 instructions: a 507-character name (a block of 257) is the longest whose filter
// is attached; one character more is refused. (LCM's own names stop at 63 characters.)
TEST(LcmDatagramFilter, TheLongestNameAJumpReachesIsAttached) {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  EXPECT_TRUE(keepOnlyLcmChannels(fd, {std::string(507, 'A')}, false));
  EXPECT_FALSE(keepOnlyLcmChannels(fd, {std::string(508, 'A')}, false));
  close(fd);
}

// The filter goes on the process's IPv4 UDP sockets bound to the bus's port: one bound on
// loopback is found by its port; a datagram socket of another family has no port and is
// never found, whatever port is asked for (here 1).
TEST(LcmDatagramFilter, OnlyIpv4UdpSocketsAreFoundByTheirPort) {
  const int udp = socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(udp, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(bind(udp, reinterpret_cast<const sockaddr*>(&addr), sizeof addr), 0);
  socklen_t size = sizeof addr;
  ASSERT_EQ(getsockname(udp, reinterpret_cast<sockaddr*>(&addr), &size), 0);
  EXPECT_TRUE(udpSocketsOnPort(ntohs(addr.sin_port)).contains(udp));

  const int local = socket(AF_UNIX, SOCK_DGRAM, 0);
  ASSERT_GE(local, 0);
  EXPECT_FALSE(udpSocketsOnPort(1).contains(local));
  EXPECT_FALSE(udpSocketsOnPort(ntohs(addr.sin_port)).contains(local));
  close(local);
  close(udp);
}

TEST(LcmDatagramFilter, NodesOffUdpmHaveNoFilter) {
  LcmNode node("test-node", "memq://");
  node.subscribeRaw("SCAN", [](const lcm::ReceiveBuffer*) {});
  EXPECT_FALSE(node.filtersChannels());
  EXPECT_EQ(node.kernelDrops(), -1);
}

}  // namespace
}  // namespace marblebot
