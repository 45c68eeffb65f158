// LcmNode on a log (file://): every recorded event reaches the node's handlers in order,
// what the node publishes is recorded to out=, the log's end ends spinOnce, and a bad URL
// or a missing file is a one-line InputError.
#include "common/lcm_log_feed.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <marblebot/drive_command_t.hpp>
#include <string>
#include <vector>

#include "common/input_error.h"
#include "common/lcm_node.h"

namespace marblebot {
namespace {

namespace fs = std::filesystem;

class LogFeedTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("lcm_log_feed_test." + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // DRIVE ticks 0..n-1, a garbage DRIVE after the second and an OTHER message in between.
  std::string writeLog(int n) {
    const std::string path = (dir_ / "in.lcmlog").string();
    lcm::LogFile log(path, "w");
    std::int64_t t = 1000;
    auto write = [&](const std::string& channel, std::vector<std::uint8_t> bytes) {
      lcm::LogEvent event{};
      event.timestamp = t++;
      event.channel = channel;
      event.datalen = static_cast<int32_t>(bytes.size());
      event.data = bytes.data();
      log.writeEvent(&event);
    };
    for (int k = 0; k < n; ++k) {
      drive_command_t cmd{};
      cmd.tick = k;
      cmd.utime = k * 100000;
      std::vector<std::uint8_t> bytes(cmd.getEncodedSize());
      cmd.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
      write("DRIVE", bytes);
      if (k == 1) write("DRIVE", {1, 2, 3});
      write("OTHER", {9});
    }
    return path;
  }

  fs::path dir_;
};

TEST_F(LogFeedTest, NodeSeesEveryEventInOrderAndStopsAtTheEnd) {
  const std::string in = writeLog(5);
  const std::string out = (dir_ / "out.lcmlog").string();
  std::vector<std::int64_t> ticks;
  {
    LcmNode node("echo", "file://" + in + "?out=" + out);
    EXPECT_TRUE(node.readsLog());
    node.subscribe<drive_command_t>("DRIVE", [&](const drive_command_t& m) {
      ticks.push_back(m.tick);
      drive_command_t answer = m;
      answer.linear = 2.0 * static_cast<double>(m.tick);
      node.publish("ECHO", answer);
    });
    int spins = 0;
    while (node.spinOnce(100)) ASSERT_LT(++spins, 100) << "the log's end must end the loop";
    EXPECT_EQ(node.counters().decode_errors, 1);
  }
  EXPECT_EQ(ticks, (std::vector<std::int64_t>{0, 1, 2, 3, 4}));

  lcm::LogFile recorded(out, "r");
  ASSERT_TRUE(recorded.good());
  std::vector<double> linear;
  while (const lcm::LogEvent* e = recorded.readNextEvent()) {
    EXPECT_EQ(e->channel, "ECHO") << "only what the node published (no HEARTBEAT)";
    drive_command_t m{};
    ASSERT_GE(m.decode(e->data, 0, e->datalen), 0);
    linear.push_back(m.linear);
  }
  EXPECT_EQ(linear, (std::vector<double>{0, 2, 4, 6, 8}));
}

TEST_F(LogFeedTest, BadUrlsAndFilesAreInputErrors) {
  EXPECT_FALSE(parseLogUrl("udpm://239.255.76.67:7667?ttl=0"));
  EXPECT_FALSE(parseLogUrl("memq://"));
  EXPECT_EQ(parseLogUrl("file:///a/b.lcmlog?mode=r&out=/c")->path, "/a/b.lcmlog");
  EXPECT_EQ(parseLogUrl("file:///a/b.lcmlog?mode=r&out=/c")->out, "/c");
  EXPECT_THROW(parseLogUrl("file:///a/b.lcmlog?mode=w"), InputError);
  EXPECT_THROW(parseLogUrl("file:///a/b.lcmlog?speed=2"), InputError);
  EXPECT_THROW(parseLogUrl("file://"), InputError);
  try {
    LcmNode node("x", "file://" + (dir_ / "missing.lcmlog").string());
    FAIL() << "a missing log must not open";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.lcmlog"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace marblebot
