// The steps from a grid cell to its neighbours, as column and row offsets (rows counted
// down, image order). The searches over grids (A*, the roadmap's flood fills, the oracle,
// room segmentation) and the cluttered maps' ragged wall edges take them from here rather
// than from parallel arrays of offsets and an index loop, so a step past the last neighbour
// cannot be written.
#pragma once

#include <array>

namespace marblebot {

struct GridStep {
  int dc = 0;  // column offset
  int dr = 0;  // row offset
  bool diagonal = false;
};

// The four neighbours sharing a side: east, west, south, north.
inline constexpr std::array<GridStep, 4> kSideSteps = {{{1, 0}, {-1, 0}, {0, 1}, {0, -1}}};

// All eight: the four sides in kSideSteps' order, then the diagonals. Searches expand in
// this order, so it decides between paths of equal cost: fixed here once for all of them.
inline constexpr std::array<GridStep, 8> kEightSteps = {{{1, 0, false},
                                                         {-1, 0, false},
                                                         {0, 1, false},
                                                         {0, -1, false},
                                                         {1, 1, true},
                                                         {1, -1, true},
                                                         {-1, 1, true},
                                                         {-1, -1, true}}};

}  // namespace marblebot
