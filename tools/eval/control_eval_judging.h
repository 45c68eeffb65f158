// How marblebot-control-eval judges a run (issue 14): by the simulator's truth, never by
// the controller's own "arrived" flag, and a run that touched a wall has failed even when
// it arrived. Pure functions, so the rule is unit-tested (test/tools/) apart from the
// simulator loop that applies it.
#pragma once

#include <cstdint>

#include "common/geometry.h"

namespace marblebot::control {

// Whether the robot centre, at its true position, is within `tolerance` (m) of the goal:
// the straight-line distance, whatever the controller believes.
inline bool reachedByTruth(const Vec2& true_position, const Vec2& goal, double tolerance) {
  return (true_position - goal).norm() <= tolerance;
}

// A run succeeds when it reached its goal by the truth and never collided with a wall.
inline bool runSucceeded(bool reached, std::int64_t wall_collisions) {
  return reached && wall_collisions == 0;
}

}  // namespace marblebot::control
