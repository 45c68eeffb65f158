// The static walls as few boxes: occupied cells of the occupancy grid merged into
// rectangles, so ODE collides the robot against hundreds of boxes instead of thousands of
// cells.
#pragma once

#include <vector>

#include "common/grid_map.h"

namespace marblebot::sim {

// A rectangle of cells [col, col + cols) x [row, row + rows) in image order.
struct CellRect {
  int col = 0;
  int row = 0;
  int cols = 0;
  int rows = 0;
};

// Greedy maximal rectangles: scanning in image order, each occupied cell not yet covered
// starts a rectangle that grows right as far as it can, then down while the whole row
// segment stays occupied and uncovered. The rectangles are disjoint and cover exactly
// the occupied cells (unknown and free cells are not walls).
std::vector<CellRect> mergeWallCells(const GridMap& grid);

// World-frame centre and size of a rectangle (x east, y north).
struct WallBox {
  double cx = 0, cy = 0;  // m
  double sx = 0, sy = 0;  // m
};
WallBox toWallBox(const GridMap& grid, const CellRect& rect);

// Four boxes just outside the image: everything outside the map is wall (GridMap::at),
// and the reference bigworld has free pixels on its border.
std::vector<WallBox> borderBoxes(const GridMap& grid, double thickness = 1.0);

}  // namespace marblebot::sim
