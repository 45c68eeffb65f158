// Where the marbles start: drawn by a seeded RNG from free space only, weighted by the
// world's per-room spawn weights (uniform over the free area when the world has none).
#pragma once

#include <cstdint>
#include <vector>

#include "common/world.h"
#include "sim/scene.h"

namespace marblebot::sim {

struct SpawnRules {
  int count = 20;
  double radius = 0.5;         // m
  double start_keepout = 0.6;  // m between the robot start and a marble's surface
  double margin = 1e-3;        // m of air between a marble and a wall or another marble
};

// `count` marbles with ids 0..count-1, none in or touching a wall, none overlapping
// another, none within start_keepout of the robot start. Same world, rules and seed =>
// the same marbles. Drawn at random; if a marble finds no place in 20,000 draws (a world
// filled near its capacity) all are taken instead from the greedy packing of
// common/marble_capacity.h, a seeded choice of its places. Throws std::runtime_error,
// saying how many fit, if the free space cannot hold them.
std::vector<SceneMarble> spawnMarbles(const World& world, const SpawnRules& rules,
                                      std::uint64_t seed);

}  // namespace marblebot::sim
