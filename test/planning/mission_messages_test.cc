#include "planning/mission_messages.h"

#include <gtest/gtest.h>

#include <cmath>

namespace marblebot::planning {
namespace {

marble_t marble(int id, double x, double y, std::int8_t source) {
  marble_t m{};
  m.id = id;
  m.x = x;
  m.y = y;
  m.source = source;
  return m;
}

TEST(MissionMessages, SightingsKeepFiniteMarblesAndConfirmOnlyFused) {
  marble_list_t m{};
  m.marbles = {marble(3, 1.0, 2.0, marble_t::SOURCE_FUSED),
               marble(4, NAN, 0.0, marble_t::SOURCE_FUSED),
               marble(5, -1.0, 0.5, marble_t::SOURCE_LIDAR)};
  m.nmarbles = 3;
  const auto s = sightingsFromMessage(m);
  ASSERT_TRUE(s);
  ASSERT_EQ(s->marbles.size(), 2u);
  EXPECT_EQ(s->marbles[0].id, 3);
  EXPECT_TRUE(s->marbles[0].confirmed);
  EXPECT_EQ(s->marbles[0].position, Vec2(1.0, 2.0));
  EXPECT_EQ(s->marbles[1].id, 5);
  EXPECT_FALSE(s->marbles[1].confirmed);  // one sensor only: a candidate
  EXPECT_EQ(s->not_finite, std::vector<int>{4});
}

TEST(MissionMessages, AListWhoseCountDisagreesIsRefused) {
  marble_list_t m{};
  m.marbles = {marble(1, 0.0, 0.0, marble_t::SOURCE_FUSED)};
  m.nmarbles = 2;
  EXPECT_FALSE(sightingsFromMessage(m));
}

TEST(MissionMessages, OnlyAFiniteCollectionIsACollection) {
  marble_event_t m{};
  m.x = 2.0;
  m.y = 3.0;
  bool bad = true;
  EXPECT_FALSE(collectedAt(m, &bad));  // seen, not collected
  EXPECT_FALSE(bad);
  m.collected = true;
  const auto where = collectedAt(m, &bad);
  ASSERT_TRUE(where);
  EXPECT_FALSE(bad);
  EXPECT_EQ(*where, Vec2(2.0, 3.0));
  m.y = INFINITY;
  EXPECT_FALSE(collectedAt(m, &bad));
  EXPECT_TRUE(bad);
}

TEST(MissionMessages, RoomsNeedTheirCount) {
  room_plan_t m{};
  m.rooms = {4, 2, 7};
  m.nrooms = 3;
  EXPECT_EQ(roomsFromMessage(m), (std::vector<int>{4, 2, 7}));
  m.nrooms = 2;
  EXPECT_FALSE(roomsFromMessage(m));
}

}  // namespace
}  // namespace marblebot::planning
