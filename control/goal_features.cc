#include "control/goal_features.h"

#include <algorithm>
#include <cmath>

namespace marblebot::control {

GoalFeatures goalFeatures(const Pose2D& pose, const Goal& goal, double marble_radius) {
  GoalFeatures g;
  g.local = toLocal(pose, goal.position);
  g.marble = goal.kind == GoalKind::kMarble;
  g.distance = g.local.norm();
  if (g.marble) g.distance = std::max(0.0, g.distance - marble_radius);
  g.bearing = std::atan2(g.local.y(), g.local.x());
  return g;
}

}  // namespace marblebot::control
