// The simulator's state as LCM messages (the node's only translation layer).
#pragma once

#include <marblebot/image_t.hpp>
#include <marblebot/laser_scan_t.hpp>
#include <marblebot/marble_event_t.hpp>
#include <marblebot/pose2d_t.hpp>
#include <marblebot/sim_status_t.hpp>
#include <string>
#include <vector>

#include "sim/simulator.h"

namespace marblebot::sim {

laser_scan_t toScanMessage(const Simulator& sim, const std::vector<float>& ranges);
image_t toImageMessage(const Simulator& sim, const RgbImage& image);
pose2d_t toPoseMessage(const Simulator& sim, const Pose2D& pose, const Twist& twist);
marble_event_t toEventMessage(const MarbleEvent& event);
sim_status_t toStatusMessage(const Simulator& sim, const std::string& mode, bool paused,
                             double real_time_factor);

}  // namespace marblebot::sim
