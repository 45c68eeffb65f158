// pose2d_t -> Pose2D, for the nodes that take POSE_TRUTH or ODOM: a pose whose x, y or theta
// is not finite is bad input (nullopt), which each node counts and drops.
#pragma once

#include <marblebot/pose2d_t.hpp>
#include <optional>

#include "common/geometry.h"

namespace marblebot {

std::optional<Pose2D> poseFromMessage(const pose2d_t& msg);

}  // namespace marblebot
