// Small worlds for the simulator tests, written into a fresh temporary folder.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "common/world.h"
#include "sim/config.h"
#include "test/common/world_fixture.h"

namespace marblebot::testing {

class SimWorldTest : public TempWorldDir {
 protected:
  // An open walled square of `pixels` x `pixels` at 0.1 m/px, origin at its centre,
  // the robot at the origin heading +x.
  World openWorld(int pixels = 200, int marbles = 0, double radius = 0.5) {
    writeBoxImage("open.png", pixels, pixels);
    const double half = 0.05 * pixels;
    return loadWorld(writeText(
        "open.yaml", "image: open.png\nresolution: 0.1\norigin: [" + std::to_string(-half) + ", " +
                         std::to_string(-half) +
                         ", 0.0]\nwall_height: 2.0\nrobot: { start: [0.0, 0.0, 0.0] }\n"
                         "marbles: { count: " +
                         std::to_string(marbles) + ", radius: " + std::to_string(radius) + " }\n"));
  }

  // Exact physics without odometry noise, for the kinematic checks.
  static sim::SimConfig quietConfig() {
    sim::SimConfig config;
    config.odometry.slip_sigma = 0.0;
    config.lidar.noise_sigma = 0.0;
    return config;
  }
};

}  // namespace marblebot::testing
