// Doorways found in a room label image: where two rooms' cells touch (4-neighbours), each
// connected stretch of that boundary is one doorway.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "common/grid_map.h"
#include "planning/room_graph.h"

namespace marblebot::planning {

// labels: CV_32S on grid, 0 = no room. Doorways ordered by (room_a, room_b, position row,
// column) so the result does not depend on the scan order.
std::vector<Doorway> findDoorways(const cv::Mat& labels, const GridMap& grid);

}  // namespace marblebot::planning
