// The evaluation oracle (never used by the mission): the shortest collision-free path
// length between two points for a disc robot, by Lazy Theta* (Nash, Koenig & Tovey 2010:
// any-angle A* whose parent pointers jump along lines of sight) on a fine configuration-
// space grid. The map is subdivided `subdivide` times per side; a fine cell is free when
// its centre is at least robot_radius from every wall cell (exact Euclidean distance
// transform), so the C-space boundary is within half a fine cell of the true one. Theta*
// paths bend only at C-space corners but are not guaranteed optimal; the error against an
// analytic case is measured in test/planning/oracle_test.cc (docs/planning.md).
#pragma once

#include <optional>
#include <vector>

#include "common/geometry.h"
#include "common/grid_map.h"

namespace marblebot::planning {

struct OracleConfig {
  double robot_radius = 0.3;  // m
  int subdivide = 2;          // fine cells per map cell side
  // A point closer to a wall than the radius (a marble in a corner, a start on a wall's
  // skin) is moved to the nearest free fine cell within this distance.
  double snap_radius = 0.5;  // m
};

class Oracle {
 public:
  Oracle(const GridMap& map, const OracleConfig& config);

  // Shortest path length a -> b (m), or none when either point is not in free C-space
  // (after snapping) or they are not connected.
  std::optional<double> length(const Vec2& a, const Vec2& b) const;
  // Lengths from `source` to each of `targets` in one search (none where unreachable).
  std::vector<std::optional<double>> lengthsFrom(const Vec2& source,
                                                 const std::vector<Vec2>& targets) const;
  // The any-angle path a -> b (world points, a first), empty when none: for pictures.
  std::vector<Vec2> path(const Vec2& a, const Vec2& b) const;

  bool freeAt(const Vec2& p) const;
  double resolution() const { return res_; }
  // Whether the segment a -> b stays in free C-space: every fine cell it enters is free,
  // and where it passes exactly through a cell corner, both cells beside it too.
  bool lineOfSight(const Vec2& a, const Vec2& b) const;

 private:
  struct Search;
  int index(int col, int row) const { return row * w_ + col; }
  std::optional<int> cellOf(const Vec2& p) const;  // snapped free fine cell
  Vec2 centre(int i) const;
  // Lazy Theta* from `source`; stops when every cell in `stop_at` is closed (all if empty).
  Search run(const Vec2& source, int source_cell, const std::vector<int>& stop_at,
             const Vec2* heuristic_goal) const;
  // How a search reaches the exact target in its closed cell t: the path's length, and
  // whether its last leg leaves from t's centre rather than from t's parent.
  struct TargetEnd {
    double length;
    bool via_centre;
  };
  TargetEnd endOnTarget(const Search& s, const Vec2& source, int t, const Vec2& target) const;

  OracleConfig config_;
  double res_ = 0.1;
  int w_ = 0;
  int h_ = 0;
  Vec2 origin_ = Vec2::Zero();      // world position of the fine grid's lower-left corner
  std::vector<std::uint8_t> free_;  // fine cells, row 0 at the top
};

}  // namespace marblebot::planning
