#include "learning/event_message.h"

#include <gtest/gtest.h>

#include <cmath>

namespace marblebot::learning {
namespace {

marble_event_t event() {
  marble_event_t m{};
  m.utime = 1500000;
  m.id = 7;
  m.x = 1.0;
  m.y = -2.0;
  m.room = 3;
  m.collected = true;
  m.remaining = 4;
  m.total = 10;
  return m;
}

TEST(EventMessage, EveryFieldComesAcross) {
  const auto e = eventFromMessage(event());
  ASSERT_TRUE(e);
  EXPECT_EQ(e->utime, 1500000);
  EXPECT_EQ(e->id, 7);
  EXPECT_EQ(e->x, 1.0);
  EXPECT_EQ(e->y, -2.0);
  EXPECT_EQ(e->room, 3);
  EXPECT_TRUE(e->collected);
  EXPECT_EQ(e->remaining, 4);
  EXPECT_EQ(e->total, 10);
}

TEST(EventMessage, NegativeCountsAndNonFinitePositionsAreRefused) {
  auto m = event();
  m.id = -1;
  EXPECT_FALSE(eventFromMessage(m));
  m = event();
  m.total = -1;
  EXPECT_FALSE(eventFromMessage(m));
  m = event();
  m.remaining = -1;
  EXPECT_FALSE(eventFromMessage(m));
  m = event();
  m.x = NAN;
  EXPECT_FALSE(eventFromMessage(m));
  m = event();
  m.y = -INFINITY;
  EXPECT_FALSE(eventFromMessage(m));
  m = event();
  m.id = 0;
  m.remaining = 0;
  m.total = 0;  // a building without marbles
  EXPECT_TRUE(eventFromMessage(m));  // zero is a count, not an error
}

}  // namespace
}  // namespace marblebot::learning
