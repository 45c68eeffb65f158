// Small maps drawn as text for the planning tests: '#' wall, '.' free, one row per
// string, the first string the north edge; the lower-left corner at the world origin.
#pragma once

#include <string>
#include <vector>

#include "common/grid_map.h"

namespace marblebot::planning::testing {

inline GridMap textMap(const std::vector<std::string>& rows, double resolution) {
  const int h = static_cast<int>(rows.size());
  const int w = static_cast<int>(rows.front().size());
  std::vector<Cell> cells;
  for (const auto& row : rows) {
    for (char c : row) cells.push_back(c == '#' ? Cell::kOccupied : Cell::kFree);
  }
  return GridMap(w, h, resolution, Vec2::Zero(), std::move(cells));
}

// A w × h map (cells) with a wall border, for drawing blocks into.
inline std::vector<std::string> boxRows(int w, int h) {
  std::vector<std::string> rows(h, std::string(w, '.'));
  for (int c = 0; c < w; ++c) rows.front()[c] = rows.back()[c] = '#';
  for (auto& row : rows) row.front() = row.back() = '#';
  return rows;
}

// Fills cells [c0, c1) × [r0, r1) (rows counted from the north edge) with `what`.
inline void fill(std::vector<std::string>& rows, int c0, int r0, int c1, int r1, char what = '#') {
  for (int r = r0; r < r1; ++r) {
    for (int c = c0; c < c1; ++c) rows[r][c] = what;
  }
}

}  // namespace marblebot::planning::testing
