#include "common/marble_capacity.h"

#include <algorithm>
#include <cmath>

#include "common/clearance.h"
#include "common/wall_distance.h"

namespace marblebot {
namespace {

// Candidate centres lie on a lattice at most 5 cm apart: the cell centres of a fine map,
// k x k points per cell of a coarse one (at 0.5 m/px, cell centres alone would space
// marbles in steps of 0.5 m and waste most of the floor).
constexpr double kCandidateStep = 0.05;  // m

}  // namespace

std::vector<Vec2> packMarbles(const GridMap& grid, const MarbleFit& fit, std::size_t limit) {
  std::vector<Vec2> placed;
  if (grid.width() == 0 || !(fit.radius > 0) || limit == 0) return placed;
  const cv::Mat clearance = clearanceMetres(grid);
  const double res = grid.resolution();
  const int k = std::max(1, static_cast<int>(std::ceil(res / kCandidateStep - 1e-9)));
  const double step = res / k;
  const int cols = grid.width() * k, rows = grid.height() * k;
  const double wall_gap = fit.radius + fit.margin;
  const double start_gap = fit.radius + fit.start_keepout;
  const double pair_gap = 2.0 * fit.radius + fit.margin;
  // The transform is measured from cell centres; a point of the cell may be up to half a
  // diagonal nearer a wall, so it only pre-selects; the exact distance decides.
  const double coarse_gap = wall_gap - 0.5 * std::sqrt(2.0) * res;
  // Candidate (row 0 at the north edge, like the image) -> world point.
  const double x0 = grid.origin().x(), y_top = grid.origin().y() + grid.heightMetres();
  auto point = [&](int c, int r) { return Vec2{x0 + (c + 0.5) * step, y_top - (r + 0.5) * step}; };
  // Candidates within a pair gap of a placed marble, marked exactly, so that the pair
  // test is one lookup.
  cv::Mat blocked(rows, cols, CV_8U, cv::Scalar(0));
  const int reach = static_cast<int>(std::ceil(pair_gap / step));
  auto block = [&](int col, int row, const Vec2& p) {
    for (int r = std::max(0, row - reach); r <= std::min(rows - 1, row + reach); ++r) {
      auto* line = blocked.ptr<std::uint8_t>(r);
      for (int c = std::max(0, col - reach); c <= std::min(cols - 1, col + reach); ++c) {
        if ((point(c, r) - p).norm() <= pair_gap) line[c] = 1;
      }
    }
  };
  for (int row = 0; row < rows; ++row) {
    const float* clear = clearance.ptr<float>(row / k);
    const auto* taken = blocked.ptr<std::uint8_t>(row);
    for (int col = 0; col < cols; ++col) {
      const float cell_clearance = clear[col / k];
      if (cell_clearance <= coarse_gap || taken[col]) continue;
      const Vec2 p = point(col, row);
      if ((p - fit.start).norm() <= start_gap) continue;
      if (distanceToObstacle(grid, p, cell_clearance + 1.5 * res) <= wall_gap) continue;
      block(col, row, p);
      placed.push_back(p);
      if (placed.size() >= limit) return placed;
    }
  }
  return placed;
}

int marbleCapacity(const GridMap& grid, const MarbleFit& fit, std::size_t limit) {
  return static_cast<int>(packMarbles(grid, fit, limit).size());
}

}  // namespace marblebot
