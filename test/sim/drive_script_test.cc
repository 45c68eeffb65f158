#include "sim/drive_script.h"

#include <gtest/gtest.h>

#include <numbers>

#include "common/input_error.h"

namespace marblebot::sim {
namespace {

TEST(DriveScriptTest, ParsesTheExample) {
  const auto s = parseDriveScript("forward 2 s, turn 90 deg, forward 3 s", {1.0, 0.5});
  ASSERT_EQ(s.size(), 3u);
  EXPECT_DOUBLE_EQ(s[0].duration, 2.0);
  EXPECT_DOUBLE_EQ(s[0].command.linear, 1.0);
  EXPECT_NEAR(s[1].duration, 0.5 * std::numbers::pi / 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(s[1].command.angular, 0.5);
  EXPECT_DOUBLE_EQ(s[1].command.linear, 0.0);
  EXPECT_NEAR(scriptDuration(s), 5.0 + std::numbers::pi, 1e-12);
}

TEST(DriveScriptTest, UnitsAndDirections) {
  const auto s = parseDriveScript("back 1 m, right 1.5 rad, turn -90 deg, wait 2 s", {0.5, 1.0});
  ASSERT_EQ(s.size(), 4u);
  EXPECT_DOUBLE_EQ(s[0].duration, 2.0);
  EXPECT_DOUBLE_EQ(s[0].command.linear, -0.5);
  EXPECT_DOUBLE_EQ(s[1].command.angular, -1.0);
  EXPECT_DOUBLE_EQ(s[1].duration, 1.5);
  EXPECT_DOUBLE_EQ(s[2].command.angular, -1.0);
  EXPECT_DOUBLE_EQ(s[3].command.linear, 0.0);
}

TEST(DriveScriptTest, PlaysBackOnTime) {
  const auto s = parseDriveScript("forward 1 s, left 1 rad", {0.5, 1.0});
  EXPECT_DOUBLE_EQ(scriptCommandAt(s, 0.0).linear, 0.5);
  EXPECT_DOUBLE_EQ(scriptCommandAt(s, 0.9).linear, 0.5);
  EXPECT_DOUBLE_EQ(scriptCommandAt(s, 1.0).angular, 1.0);  // 10 ticks of 0.1 s, not 11
  EXPECT_DOUBLE_EQ(scriptCommandAt(s, 1.9).angular, 1.0);
  EXPECT_DOUBLE_EQ(scriptCommandAt(s, 2.0).angular, 0.0);
  EXPECT_DOUBLE_EQ(scriptCommandAt(s, 99.0).linear, 0.0);
}

TEST(DriveScriptTest, MeanOverATickKeepsTheAngle) {
  const auto s = parseDriveScript("left 90 deg, forward 1 s", {1.0, 0.5});  // 3.1416 s turn
  double angle = 0.0, distance = 0.0;
  for (int tick = 0; tick < 60; ++tick) {
    const DriveCommand c = scriptCommandOver(s, 0.1 * tick, 0.1);
    angle += 0.1 * c.angular;
    distance += 0.1 * c.linear;
  }
  EXPECT_NEAR(angle, 0.5 * std::numbers::pi, 1e-12);
  EXPECT_NEAR(distance, 1.0, 1e-12);
  // A tick inside one segment is that segment's command.
  EXPECT_DOUBLE_EQ(scriptCommandOver(s, 1.0, 0.1).angular, 0.5);
  // A tick of no length is the command at its start, across a segment's end too.
  for (const double t : {1.0, 3.14159, 3.2}) {
    EXPECT_DOUBLE_EQ(scriptCommandOver(s, t, 0.0).angular, scriptCommandAt(s, t).angular) << t;
    EXPECT_DOUBLE_EQ(scriptCommandOver(s, t, 0.0).linear, scriptCommandAt(s, t).linear) << t;
  }
}

TEST(DriveScriptTest, BadScriptsAreInputErrors) {
  for (const char* bad : {"", "fly 2 s", "forward", "forward 2", "forward 2 km", "turn 90 s",
                          "forward 2 s 3", "wait -1 s", "forward nan s"}) {
    EXPECT_THROW(parseDriveScript(bad, {}), InputError) << bad;
  }
  // Speeds must be positive: 0 for either is refused, a small one is taken.
  for (const ScriptSpeeds speeds : {ScriptSpeeds{0.0, 1.0}, ScriptSpeeds{1.0, 0.0}}) {
    EXPECT_THROW(parseDriveScript("forward 1 m", speeds), InputError);
  }
  EXPECT_EQ(parseDriveScript("forward 1 m", ScriptSpeeds{1e-3, 1e-3}).size(), 1u);
}

}  // namespace
}  // namespace marblebot::sim
