// A picture of a room graph: walls black, unlabelled free cells grey, each room its own
// colour with its label at its interior point, doorways as white dots joined to the two
// rooms' interior points (the adjacency), so a segmentation can be judged at a glance.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "planning/room_graph.h"

namespace marblebot::planning {

// BGR image, about `target_width` pixels wide (each cell an integer square); `title`
// (if any) is written in the top-left corner.
cv::Mat drawRoomGraph(const RoomGraph& graph, int target_width = 1200,
                      const std::string& title = "");

}  // namespace marblebot::planning
