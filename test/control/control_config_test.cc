#include "control/control_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/input_error.h"
#include "test/control/engine_file.h"

namespace marblebot::control {
namespace {

namespace fs = std::filesystem;

std::string writeTemp(const std::string& name, const std::string& text) {
  const fs::path path = fs::temp_directory_path() / (std::to_string(::getpid()) + name);
  std::ofstream(path) << text;
  return path.string();
}

TEST(ControlConfig, ShippedYamlLoadsWithItsEngineBesideIt) {
  const ControlConfig c = loadControlConfig(testing::engineFile("control.yaml"));
  EXPECT_EQ(fs::path(c.controller.engine_path), fs::path(testing::engineFile("obstacle_goal.fll")));
  EXPECT_EQ(c.controller.limits.max_linear, 1.2);
  EXPECT_EQ(c.controller.limits.max_angular, 2.0);
  EXPECT_EQ(c.loop.goal_max_age, 1.0);
  EXPECT_EQ(c.loop.scan_timeout, 0.5);
  EXPECT_EQ(c.channels.pose, "POSE_TRUTH");
  FuzzyController controller(c.controller);  // and the engine is ready
}

TEST(ControlConfig, FieldsOverrideDefaults) {
  const std::string path = writeTemp("ctl_ok.yaml",
                                     "limits: {max_linear: 0.5}\nchannels: {pose: ODOM}\n"
                                     "engine: /elsewhere/x.fll\n");
  const ControlConfig c = loadControlConfig(path);
  EXPECT_EQ(c.controller.limits.max_linear, 0.5);
  EXPECT_EQ(c.controller.limits.max_angular, 2.0);
  EXPECT_EQ(c.channels.pose, "ODOM");
  EXPECT_EQ(c.controller.engine_path, "/elsewhere/x.fll");
  fs::remove(path);
}

TEST(ControlConfig, BadFieldNamesFileAndField) {
  const std::string path = writeTemp("ctl_bad.yaml", "limits: {max_angular: -1}\n");
  try {
    loadControlConfig(path);
    FAIL() << "accepted a negative limit";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), path);
    EXPECT_EQ(e.field(), "limits.max_angular");
  }
  fs::remove(path);
}

// The side sector must have a width: equal angles, or the bounds swapped, are refused
// naming the upper bound; a sector a hair wide is taken.
TEST(ControlConfig, TheSideSectorMustBeWide) {
  for (const std::string angles : {"{side_min_angle: 1.2, side_max_angle: 1.2}",
                                   "{side_min_angle: 1.4, side_max_angle: 1.2}"}) {
    const std::string path = writeTemp("ctl_side.yaml", "scan: " + angles + "\n");
    try {
      loadControlConfig(path);
      ADD_FAILURE() << "accepted " << angles;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "scan.side_max_angle") << angles;
    }
    fs::remove(path);
  }
  const std::string path =
      writeTemp("ctl_side.yaml", "scan: {side_min_angle: 1.2, side_max_angle: 1.2001}\n");
  EXPECT_NEAR(loadControlConfig(path).controller.scan.side_max_angle, 1.2001, 1e-12);
  fs::remove(path);
}

}  // namespace
}  // namespace marblebot::control
