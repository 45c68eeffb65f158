#include "common/pose_message.h"

#include <cmath>

namespace marblebot {

std::optional<Pose2D> poseFromMessage(const pose2d_t& msg) {
  if (!std::isfinite(msg.x) || !std::isfinite(msg.y) || !std::isfinite(msg.theta)) {
    return std::nullopt;
  }
  return Pose2D{msg.x, msg.y, msg.theta};
}

}  // namespace marblebot
