// Viewpoints of a room: where the robot should stand so that its sensors see all of the
// room's free floor. Candidates lie on a lattice over the room's cells that are well
// clear of the walls; each knows which of the room's cells an all-round look from it
// reaches (ray casting on the map, planning/coverage.h). The robot's lidar covers 260° and
// it arrives from where it already looked, so an all-round look is the model for choosing;
// what was really seen is measured by the mission's SeenGrid along the driven path.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "common/geometry.h"
#include "common/grid_map.h"
#include "planning/coverage.h"

namespace marblebot::planning {

struct ViewpointConfig {
  double spacing = 1.5;        // m between candidate positions
  double min_clearance = 0.7;  // m from walls (robot radius plus room to turn)
  double range = 7.0;          // m, what a look from a candidate counts (under the lidar's 8)
  double ray_step = 0.01;      // rad
};

struct Viewpoint {
  Vec2 position;
  std::vector<int> sees;  // grid indices of the room's free cells in view, ascending
};

struct RoomViews {
  int label = 0;
  std::vector<int> cells;  // the room's free cells, grid indices ascending
  std::vector<Viewpoint> candidates;
};

// Candidates for one room. `cells` are its free cells on `grid`; `clearance` is
// clearanceMetres(grid); `fallback` (a free interior point) is the one candidate when no
// lattice point is clear enough (a closet).
RoomViews roomViews(const GridMap& grid, const cv::Mat& clearance, int label,
                    const std::vector<Pixel>& cells, const Vec2& fallback,
                    const ViewpointConfig& config);

// Room cells a viewpoint sees that `seen` has not.
int unseenGain(const Viewpoint& view, const SeenGrid& seen);

// The viewpoint to drive to next: among the candidates not `used` that add at least
// `min_gain` unseen cells, the one with the most unseen cells per metre of straight-line
// travel from `robot`, plus 2 m (so that a near viewpoint with little to add does not win
// over a rich one a little farther); the first among equals. -1 when none adds enough.
int nextViewpointIndex(const RoomViews& views, const std::vector<bool>& used, const SeenGrid& seen,
                       const Vec2& robot, int min_gain);

// Greedy set cover (the classic ln n approximation): candidate indices in the order
// chosen, each adding the most unseen cells (the first among equals), until `target` of
// the room's cells is seen or no candidate adds any. `seen` is what was seen before (it is
// not modified).
std::vector<int> greedyCover(const RoomViews& views, const SeenGrid& seen, double target);

}  // namespace marblebot::planning
