// True wall lines derived from the map itself, so lines can be scored on any map: diagonal
// walls, ragged edges, furniture. The simulator's lidar hits the faces between free and
// non-free cells, so the walls are the boundary of free space traced along those faces
// (crack following: every face once, with the non-free side on a fixed hand; where two
// non-free cells touch only at a corner they are one obstacle, as a ray cannot pass
// between them), split into straight pieces wherever a face midpoint strays more than
// `tolerance` from the chord of its piece (split and merge), each piece fitted by total
// least squares to its faces' endpoints. The bound (on the face midpoints) is 3 cm: below
// the 5 cm the scoring allows a line, above the half cell by which the face midpoints of a
// digital straight line stray from it at 0.05 m cells, so a diagonal wall stays one line
// there; a one-cell step splits a wall at 0.1 m cells and coarser (where a diagonal wall
// would fragment: the project's coarse maps have none), a 5 cm step at 0.05 m cells does
// not (the lidar's line fit, within 2 cm + 3σ, does not split it either).
#pragma once

#include <optional>
#include <unordered_map>
#include <vector>

#include "common/grid_map.h"
#include "perception/line_fit.h"

namespace marblebot::perception::eval {

struct MapWall {
  Line line;               // world frame: TLS normal form, endpoints the ends of its faces
  int faces = 0;           // cell faces on it
  double max_error = 0.0;  // m, the farthest face midpoint from the line (≤ the error bound)
};

class WallTruth {
 public:
  // tolerance ≤ 0: the default for the grid's resolution.
  explicit WallTruth(const GridMap& grid, double tolerance = 0.0);
  // 3 cm, whatever the resolution (see above).
  static double defaultTolerance(double resolution);

  const std::vector<MapWall>& walls() const { return walls_; }
  double tolerance() const { return tolerance_; }
  // The wall a noise-free hit lies on: the one holding the cell face under it. nullopt off
  // every face (within `on_face`) and on a grid vertex (two faces meet there).
  std::optional<int> wallOfHit(const Vec2& hit, double on_face = 1e-3) const;

 private:
  struct Face {
    Vec2 a, b;  // world frame, in tracing order
  };
  void traceLoops(const GridMap& grid, std::vector<std::vector<int>>* loops);
  void addPieces(const std::vector<int>& loop);
  std::int64_t faceKey(int vx, int vy, bool vertical) const;

  // The grid's geometry (the grid itself need not outlive the truth).
  int width_ = 0, height_ = 0;
  double resolution_ = 1.0;
  Vec2 origin_ = Vec2::Zero();
  double tolerance_;
  std::vector<Face> faces_;
  std::vector<std::int64_t> face_keys_;
  std::unordered_map<std::int64_t, int> wall_of_face_;
  std::vector<MapWall> walls_;
};

}  // namespace marblebot::perception::eval
