#include "tools/eval/perception_truth.h"

#include <cmath>

namespace marblebot::perception::eval {

bool matchesWall(const Line& line, const Line& wall, double max_dr, double max_dalpha) {
  const double dr = std::abs(line.r - wall.r);
  const double da = std::abs(angleDiff(line.alpha, wall.alpha));
  // Near r = 0 the normal may flip: compare with the flipped form too.
  const double dr_flip = std::abs(line.r + wall.r);
  const double da_flip = std::abs(angleDiff(line.alpha, wall.alpha + M_PI));
  if (dr_flip < max_dr && da_flip < max_dalpha) return true;
  return dr < max_dr && da < max_dalpha;
}

std::vector<Vec2> wallCorners(const GridMap& grid) {
  std::vector<Vec2> corners;
  auto occ = [&](int col, int row) { return grid.at(Pixel{col, row}) != Cell::kFree; };
  for (int row = 0; row <= grid.height(); ++row) {
    for (int col = 0; col <= grid.width(); ++col) {
      // The vertex at the top-left corner of cell (col, row) in image order.
      const bool a = occ(col - 1, row - 1), b = occ(col, row - 1), c = occ(col - 1, row),
                 d = occ(col, row);
      const int n = a + b + c + d;
      const bool diagonal = n == 2 && a == d;
      if (n == 1 || n == 3 || diagonal) {
        const double x = grid.origin().x() + col * grid.resolution();
        const double y = grid.origin().y() + (grid.height() - row) * grid.resolution();
        corners.emplace_back(x, y);
      }
    }
  }
  return corners;
}

HitTruth classifyHits(const WallTruth& walls, const std::vector<Vec2>& hits,
                      const std::vector<TruthMarble>& marbles, double marble_tolerance) {
  HitTruth truth;
  for (const Vec2& hit : hits) {
    bool on_marble = false;
    for (const TruthMarble& m : marbles) {
      if (std::abs((hit - m.centre).norm() - m.section_radius) < marble_tolerance) {
        truth.marble_beams[m.id]++;
        on_marble = true;
      }
    }
    if (on_marble) continue;
    if (auto wall = walls.wallOfHit(hit, 1e-3)) truth.wall_hits[*wall].push_back(hit);
  }
  return truth;
}

}  // namespace marblebot::perception::eval
