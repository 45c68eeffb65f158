// Path smoothing by line-of-sight shortcutting with a clearance bound: a grid path's
// staircase is replaced by the longest straight segments whose clearance is at least
// min(cap, the smallest clearance the original path had over the stretch they replace).
// So smoothing never brings the path closer to a wall than the planner had it, nor closer
// than `cap` where the planner had more room: corners are cut, doorways are not.
#pragma once

#include <vector>

#include "planning/brushfire.h"

namespace marblebot::planning {

std::vector<Vec2> shortcutPath(const Brushfire& brushfire, const std::vector<Vec2>& path,
                               double cap);

}  // namespace marblebot::planning
