// How the control evaluation judges a run (tools/eval/control_eval_judging.h): arrival by
// the true distance to the goal, and a run that hit a wall is a failure.
#include "tools/eval/control_eval_judging.h"

#include <gtest/gtest.h>

namespace marblebot::control {
namespace {

TEST(ControlEvalJudging, ArrivalIsTheTrueStraightLineDistanceWithinTheTolerance) {
  const Vec2 goal(2.0, -1.0);
  EXPECT_TRUE(reachedByTruth(goal, goal, 0.3));
  // 0.375 m east and 0.5 m north: exactly 0.625 m away (all exact in binary), on the
  // boundary, which counts.
  EXPECT_TRUE(reachedByTruth(Vec2(2.375, -0.5), goal, 0.625));
  EXPECT_FALSE(reachedByTruth(Vec2(2.375, -0.5), goal, 0.625 - 1e-9));
  // Each offset alone is within 0.3 m, the distance (0.354 m) is not: no per-axis test.
  EXPECT_FALSE(reachedByTruth(Vec2(2.25, -0.75), goal, 0.3));
  EXPECT_FALSE(reachedByTruth(Vec2(1.7 - 1e-9, -1.0), goal, 0.3)) << "west, just outside";
  EXPECT_TRUE(reachedByTruth(Vec2(1.7 + 1e-9, -1.0), goal, 0.3)) << "west, just inside";
  EXPECT_FALSE(reachedByTruth(Vec2(2.0, -0.69), goal, 0.3)) << "north, just outside";
}

TEST(ControlEvalJudging, ACollidedRunFailsEvenWhenItArrived) {
  EXPECT_TRUE(runSucceeded(true, 0));
  EXPECT_FALSE(runSucceeded(true, 1)) << "touched a wall on the way";
  EXPECT_FALSE(runSucceeded(true, 12));
  EXPECT_FALSE(runSucceeded(false, 0)) << "never arrived";
  EXPECT_FALSE(runSucceeded(false, 3));
}

}  // namespace
}  // namespace marblebot::control
