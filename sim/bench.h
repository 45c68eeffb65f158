// marblebot-sim --bench: real-time factor of the simulator in-process (no LCM), for
// physics only, + lidar, + lidar + camera, with the time per scan and per frame.
#pragma once

#include <cstdint>

#include "common/world.h"
#include "sim/config.h"

namespace marblebot::sim {

// Prints a table (or, with json, one {"metric","value","unit"} object per line) and
// returns 0.
int runBench(const World& world, const SimConfig& config, std::uint64_t seed, double seconds,
             bool json);

}  // namespace marblebot::sim
