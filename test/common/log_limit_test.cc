// common/log_limit.h: the first few occurrences, then every n-th, counted exactly.
#include "common/log_limit.h"

#include <gtest/gtest.h>

#include <vector>

namespace marblebot {
namespace {

std::vector<int> loggedOf(LogLimit limit, int n) {
  std::vector<int> logged;
  for (int i = 1; i <= n; ++i) {
    if (limit.count()) logged.push_back(i);
  }
  return logged;
}

TEST(LogLimit, FirstFewThenNone) {
  EXPECT_EQ(loggedOf(LogLimit(3), 10), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(loggedOf(LogLimit(0), 10), (std::vector<int>{}));
}

TEST(LogLimit, FirstFewThenEveryNth) {
  EXPECT_EQ(loggedOf(LogLimit(1, 50), 120), (std::vector<int>{1, 51, 101}));
  EXPECT_EQ(loggedOf(LogLimit(2, 3), 10), (std::vector<int>{1, 2, 5, 8}));
}

TEST(LogLimit, WarnLogsWithTheRunningCount) {
  LogLimit limit(2);
  testing::internal::CaptureStderr();
  for (int i = 0; i < 4; ++i) limit.warn("channel X: dropped");
  const std::string log = testing::internal::GetCapturedStderr();
  EXPECT_NE(log.find("channel X: dropped (1 so far)"), std::string::npos) << log;
  EXPECT_NE(log.find("channel X: dropped (2 so far)"), std::string::npos) << log;
  EXPECT_EQ(log.find("(3 so far)"), std::string::npos) << log;
  EXPECT_EQ(limit.total(), 4);
}

}  // namespace
}  // namespace marblebot
