#include "sim/config.h"

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "test/common/world_fixture.h"

namespace marblebot::sim {
namespace {

using marblebot::testing::TempWorldDir;

class SimConfigTest : public TempWorldDir {
 protected:
  std::string errorOf(const std::string& text) {
    try {
      loadSimConfig(writeText("c.yaml", text));
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }
};

TEST_F(SimConfigTest, ShippedFileHoldsTheDefaults) {
  const SimConfig shipped = loadSimConfig(std::string(MARBLEBOT_SOURCE_DIR) + "/sim/sim.yaml");
  const SimConfig defaults;
  EXPECT_EQ(shipped.physics.step, defaults.physics.step);
  EXPECT_EQ(shipped.physics.iterations, defaults.physics.iterations);
  EXPECT_EQ(shipped.robot.chassis_mass, defaults.robot.chassis_mass);
  EXPECT_EQ(shipped.robot.wheel_torque, defaults.robot.wheel_torque);
  EXPECT_EQ(shipped.drive.max_angular, defaults.drive.max_angular);
  EXPECT_EQ(shipped.lidar.beams, defaults.lidar.beams);
  EXPECT_EQ(shipped.lidar.angle_max, defaults.lidar.angle_max);
  EXPECT_EQ(shipped.camera.width, defaults.camera.width);
  EXPECT_EQ(shipped.odometry.slip_sigma, defaults.odometry.slip_sigma);
  EXPECT_EQ(shipped.timing.tick_period, defaults.timing.tick_period);
  EXPECT_EQ(shipped.stepsPerTick(), 25);
}

TEST_F(SimConfigTest, SetsASubset) {
  const SimConfig c = loadSimConfig(
      writeText("c.yaml", "drive: { max_linear: 0.5 }\ncamera: { enabled: false }\n"));
  EXPECT_EQ(c.drive.max_linear, 0.5);
  EXPECT_FALSE(c.camera_enabled);
  EXPECT_EQ(c.drive.max_angular, 2.0);
}

TEST_F(SimConfigTest, BadInputNamesFileAndField) {
  EXPECT_NE(errorOf("drive: { max_linaer: 1 }").find("drive.max_linaer: unknown key"),
            std::string::npos);
  EXPECT_NE(errorOf("physiks: {}").find("physiks: unknown key"), std::string::npos);
  EXPECT_NE(errorOf("physics: { iterations: lots }").find("physics.iterations"), std::string::npos);
  EXPECT_NE(errorOf("physics: { iterations: 2.5 }").find("expected an integer"), std::string::npos);
  EXPECT_NE(errorOf("timing: { tick_period: 0.101 }").find("timing.tick_period"),
            std::string::npos);
  EXPECT_NE(errorOf("timing: { tick_period: 0 }").find("timing.tick_period: must be > 0"),
            std::string::npos);
  EXPECT_NE(errorOf("physics: { step: 0 }").find("physics.step"), std::string::npos);
  EXPECT_NE(errorOf("drive: [1, 2]").find("drive: expected a mapping"), std::string::npos);
  EXPECT_NE(errorOf("drive: {").find("parse error"), std::string::npos);
  EXPECT_NE(errorOf("lidar: { range_max: -1 }").find("lidar.range_max"), std::string::npos);
  EXPECT_THROW(loadSimConfig(path("missing.yaml")), InputError);
}

// The stated bounds are inclusive where the message says so: each value on its bound loads,
// one step past it is refused with the bound.
TEST_F(SimConfigTest, ValuesOnTheirStatedBoundsLoad) {
  EXPECT_EQ(errorOf("physics: { iterations: 1 }"), "no error");
  EXPECT_NE(errorOf("physics: { iterations: 0 }").find("physics.iterations: must be >= 1"),
            std::string::npos);
  EXPECT_EQ(errorOf("physics: { step: 0.02 }"), "no error");
  EXPECT_NE(errorOf("physics: { step: 0.025 }").find("physics.step: must be in (0, 0.02] s"),
            std::string::npos);
  EXPECT_EQ(errorOf("lidar: { beams: 2 }"), "no error");
  EXPECT_NE(errorOf("lidar: { beams: 1 }").find("lidar.beams: must be >= 2"), std::string::npos);
  const std::vector<std::pair<std::string, std::string>> bounds = {
      {"lidar: { range_min: 0 }", "lidar: { range_min: -0.01 }"},
      {"lidar: { noise_sigma: 0 }", "lidar: { noise_sigma: -0.001 }"},
      {"marbles: { start_keepout: 0 }", "marbles: { start_keepout: -0.1 }"},
      {"drive: { max_linear: 1.5, reject_linear: 1.5 }",
       "drive: { max_linear: 1.5, reject_linear: 1.49 }"},
      {"drive: { max_angular: 2.5, reject_angular: 2.5 }",
       "drive: { max_angular: 2.5, reject_angular: 2.49 }"},
      {"camera: { width: 1, height: 1 }", "camera: { width: 0 }"},
      {"camera: { width: 4096, height: 4096 }", "camera: { height: 4097 }"},
      {"camera: { hfov: 3.09 }", "camera: { hfov: 3.1 }"},
      // The chassis (0.17 m high) must clear the floor: its centre above 0.085 m.
      {"robot: { chassis_z: 0.09 }", "robot: { chassis_z: 0.08 }"},
  };
  for (const auto& [on_bound, past_it] : bounds) {
    EXPECT_EQ(errorOf(on_bound), "no error") << on_bound;
    EXPECT_NE(errorOf(past_it), "no error") << past_it;
  }
}

}  // namespace
}  // namespace marblebot::sim
