#include "common/sim_status_message.h"

#include <gtest/gtest.h>

namespace marblebot {
namespace {

TEST(SimStatusMessage, TheCountNeedsRemainingWithinTheTotal) {
  sim_status_t m{};
  m.marbles_total = 5;
  m.marbles_remaining = 2;
  const auto count = simCountFromMessage(m);
  ASSERT_TRUE(count);
  EXPECT_EQ(count->collected, 3);
  EXPECT_EQ(count->remaining, 2);
  m.marbles_remaining = 0;
  EXPECT_TRUE(simCountFromMessage(m));
  m.marbles_remaining = 6;
  EXPECT_FALSE(simCountFromMessage(m));
  m.marbles_remaining = -1;
  EXPECT_FALSE(simCountFromMessage(m));
}

}  // namespace
}  // namespace marblebot
