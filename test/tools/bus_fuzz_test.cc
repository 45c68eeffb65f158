// The bus fuzzer's garbage: no message of any kind decodes as its channel's type (so the
// stack counts each as a decode error and never acts on one), every channel of DESIGN.md
// is covered, and the valid samples it mutates do decode (else "truncated" and "wrong
// fingerprint" would test nothing).
#include <gtest/gtest.h>

#include <set>

#include "tools/bus_fuzz/garbage.h"

namespace marblebot::bus_fuzz {
namespace {

TEST(BusFuzzGarbage, NothingDecodesAsItsChannelsType) {
  std::mt19937_64 rng(7);
  for (const Channel& c : channels()) {
    for (int k = 0; k < kKinds; ++k) {
      for (int i = 0; i < 200; ++i) {
        const auto bytes = makeGarbage(c.type, static_cast<Kind>(k), rng);
        ASSERT_FALSE(decodesAs(c.type, bytes))
            << c.name << " " << kindName(static_cast<Kind>(k)) << " #" << i;
      }
    }
  }
}

TEST(BusFuzzGarbage, TheSamplesItMutatesAreValid) {
  std::mt19937_64 rng(8);
  for (int t = 0; t < kTypes; ++t) {
    for (int i = 0; i < 50; ++i) {
      EXPECT_TRUE(decodesAs(static_cast<Type>(t), validMessage(static_cast<Type>(t), rng))) << t;
    }
  }
}

TEST(BusFuzzGarbage, OtherTypeIsAValidMessageOfAnotherType) {
  std::mt19937_64 rng(9);
  for (int t = 0; t < kTypes; ++t) {
    const auto bytes = makeGarbage(static_cast<Type>(t), Kind::kOtherType, rng);
    int decoded_as = 0;
    for (int u = 0; u < kTypes; ++u) decoded_as += decodesAs(static_cast<Type>(u), bytes) ? 1 : 0;
    EXPECT_EQ(decoded_as, 1) << t;
  }
}

TEST(BusFuzzGarbage, EveryChannelOfTheDesignTable) {
  std::set<std::string> names;
  for (const Channel& c : channels()) names.insert(c.name);
  for (const char* n : {"SCAN", "CAMERA", "ODOM", "POSE_TRUTH", "DRIVE", "LINES", "MARBLES_LIDAR",
                        "MARBLES_CAMERA", "MARBLES", "MAP", "MARBLE_EVENT", "GOAL", "PATH",
                        "ROOM_PLAN", "MISSION", "SIM_STATUS", "SIM_CONTROL", "HEARTBEAT"}) {
    EXPECT_TRUE(names.count(n)) << n;
  }
  EXPECT_EQ(names.size(), 18u);
}

}  // namespace
}  // namespace marblebot::bus_fuzz
