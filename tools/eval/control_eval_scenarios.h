// Driving scenarios for evaluating the controller on a world's map and rooms (what
// marblebot-control-eval and the control integration tests run; evaluation code, so it
// lives in tools/eval, outside marblebot_control): random reachable goals inside
// rooms, passages through the doorways between adjacent rooms, and corridor runs. Only the
// map and the room labels are used (never marble data). Deterministic for a seed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/wall_distance.h"
#include "common/world.h"

namespace marblebot::control {

using marblebot::WallDistance;

struct EvalScenario {
  std::string kind;  // "room", "doorway", "corridor"
  int index = 0;
  Pose2D start;
  std::vector<Vec2> waypoints;  // driven in order; the last is the goal
  bool line_of_sight = false;   // a free straight line (clearance ≥ 0.35 m) start → goal
  int room_from = 0;
  int room_to = 0;
  double straight = 0.0;  // m, straight line start → goal
};

struct ScenarioConfig {
  double start_clearance = 0.6;   // m, robot centre to the nearest wall at start and goal
  double path_clearance = 0.35;   // m, what a reachable path and line of sight need
  double min_distance = 2.0;      // m between start and goal (room goals)
  double max_distance = 12.0;     // m
  double doorway_offset = 2.0;    // m from the doorway centre to start and goal
  double corridor_spacing = 4.0;  // m between corridor waypoints
};

// `count` start/goal pairs in the same room (corridor excluded when `skip_label` > 0),
// both with start_clearance, min..max apart, the goal reachable from the start inside the
// room on cells with path_clearance; rooms drawn uniformly, random start heading.
std::vector<EvalScenario> roomScenarios(const World& world, const WallDistance& walls, int count,
                                        std::uint64_t seed, const ScenarioConfig& config = {},
                                        int skip_label = 0);

// For each doorway between two labelled rooms, a passage each way: start doorway_offset
// before the doorway along its normal (heading through it ± 0.5 rad), goal as far past it.
std::vector<EvalScenario> doorwayScenarios(const World& world, const WallDistance& walls,
                                           std::uint64_t seed, const ScenarioConfig& config = {});

// End to end along room `label` (the corridor): the shortest path between its two most
// distant free cells, as waypoints every corridor_spacing, both directions.
std::vector<EvalScenario> corridorScenarios(const World& world, const WallDistance& walls,
                                            int label, const ScenarioConfig& config = {});

}  // namespace marblebot::control
