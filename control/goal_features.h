// Where the goal is from the robot: distance and bearing from the pose and the GOAL.
// For a marble the distance is to its surface, which is what the robot has to close.
#pragma once

#include "common/geometry.h"
#include "control/scan.h"

namespace marblebot::control {

struct GoalFeatures {
  double distance = 0.0;      // m, robot centre to the goal (to the marble's surface)
  double bearing = 0.0;       // rad, from the robot heading, counter-clockwise positive
  Vec2 local = Vec2::Zero();  // goal centre in the robot frame, m
  bool marble = false;
};

GoalFeatures goalFeatures(const Pose2D& pose, const Goal& goal, double marble_radius);

}  // namespace marblebot::control
