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

// Every number of the file must be positive: 0 is refused naming its key, and a value just
// above 0 is taken.
TEST(ControlConfig, EveryNumberMustBePositive) {
  for (const std::string key :
       {"limits.max_linear", "limits.max_angular", "goal.max_age", "goal.default_tolerance",
        "goal.marble_radius", "goal.marble_margin", "scan.timeout", "scan.max_range",
        "scan.front_half_width", "scan.side_min_angle", "pose.max_age"}) {
    const std::string section = key.substr(0, key.find('.')), name = key.substr(key.find('.') + 1);
    for (const std::string value : {"0", "1e-9"}) {
      const std::string path =
          writeTemp("ctl_positive.yaml", section + ": {" + name + ": " + value + "}\n");
      if (value == "0") {
        try {
          loadControlConfig(path);
          ADD_FAILURE() << "accepted " << key << " = 0";
        } catch (const InputError& e) {
          EXPECT_EQ(e.field(), key);
          EXPECT_NE(std::string(e.what()).find("must be a positive number"), std::string::npos);
        }
      } else {
        EXPECT_NO_THROW(loadControlConfig(path)) << key << " = " << value;
      }
      fs::remove(path);
    }
  }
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
