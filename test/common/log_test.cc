// The log line format: every line is "<name><tag><message>", the tag naming the level, and
// lines below the threshold are not written.
#include "common/log.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace marblebot {
namespace {

// Captures std::cerr for the lifetime of the object.
class CerrCapture {
 public:
  CerrCapture() : old_(std::cerr.rdbuf(out_.rdbuf())) {}
  ~CerrCapture() { std::cerr.rdbuf(old_); }
  std::string text() const { return out_.str(); }

 private:
  std::ostringstream out_;
  std::streambuf* old_;
};

class LogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    saved_ = logThreshold();
    setLogName("marblebot-test");
  }
  void TearDown() override {
    setLogThreshold(saved_);
    setLogName("marblebot");
  }
  LogLevel saved_ = LogLevel::kInfo;
};

TEST_F(LogTest, EachLevelHasItsOwnTag) {
  setLogThreshold(LogLevel::kDebug);
  CerrCapture capture;
  logLine(LogLevel::kInfo, "plain");
  logLine(LogLevel::kWarn, "careful");
  logLine(LogLevel::kError, "broken");
  logLine(LogLevel::kDebug, "detail");
  EXPECT_EQ(capture.text(),
            "marblebot-test: plain\n"
            "marblebot-test warning: careful\n"
            "marblebot-test error: broken\n"
            "marblebot-test debug: detail\n");
}

TEST_F(LogTest, LinesBelowTheThresholdAreNotWritten) {
  setLogThreshold(LogLevel::kWarn);
  CerrCapture capture;
  logInfo("not shown ", 1);
  logDebug("not shown ", 2);
  logWarn("shown ", 3);
  logError("shown ", 4);
  EXPECT_EQ(capture.text(), "marblebot-test warning: shown 3\nmarblebot-test error: shown 4\n");
}

}  // namespace
}  // namespace marblebot
