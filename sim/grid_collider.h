// The static walls as one ODE geom: the occupancy grid itself (issue 10). A custom geom
// class (dCreateGeomClass) whose collider, for a robot geom (box, cylinder, sphere,
// capsule), reads the grid cells under that geom's bounding box, merges the occupied ones
// of that small window into rectangles and collides the geom with each as a box (ODE's
// own box colliders, on one scratch box). The cost of a step depends on the cells near
// the robot, never on how many wall cells the map has: merging the whole map into boxes
// made a 0.05 m/px SLAM office 16,850 boxes and every step test them all (ODE's hash
// space answers dSpaceCollide2 by a linear scan of its geoms).
//
// Everything outside the image is wall (GridMap::at); unknown cells are not walls,
// matching the lidar and the camera.
#pragma once

#include <ode/ode.h>

#include <cstdint>
#include <vector>

#include "common/grid_map.h"
#include "sim/wall_boxes.h"

namespace marblebot::sim {

// At most n of the contacts, spread out: the deepest first, then each time the one farthest
// from those already taken; ties go to the earlier one, so runs repeat exactly and the
// order of the grid's rectangles decides.
void keepSpreadContacts(std::vector<dContactGeom>& found, std::size_t n);

class GridCollider {
 public:
  // Creates the grid geom in `space` (the grid is copied as a bitmap).
  GridCollider(const GridMap& grid, double wall_height, dSpaceID space);
  ~GridCollider();
  GridCollider(const GridCollider&) = delete;
  GridCollider& operator=(const GridCollider&) = delete;

  dGeomID geom() const { return geom_; }

  // The occupied cells overlapping a world-frame rectangle [x0, x1] x [y0, y1] merged
  // into rectangles (greedy, image order, clipped to the rectangle's cells). For tests.
  std::vector<CellRect> cellsUnder(double x0, double y0, double x1, double y1) const;

  // Internal: the collider of the custom class lands here (o1 = this grid's geom).
  int collide(dGeomID grid, dGeomID other, int flags, dContactGeom* contacts, int skip);

 private:
  bool occupied(int col, int row) const {
    if (col < 0 || row < 0 || col >= width_ || row >= height_) return true;
    return cells_[static_cast<std::size_t>(row) * width_ + col] != 0;
  }

  int width_ = 0, height_ = 0;
  double resolution_ = 1.0;
  double x0_ = 0.0, y_top_ = 0.0;  // world x of column 0's west edge, y of row 0's north edge
  double wall_height_ = 2.0;
  std::vector<std::uint8_t> cells_;  // 1 = occupied
  dGeomID geom_ = nullptr;
  dGeomID scratch_ = nullptr;  // a box in no space, moved onto each merged rectangle
  std::vector<dContactGeom> found_;
  mutable std::vector<std::uint8_t> window_;
};

}  // namespace marblebot::sim
