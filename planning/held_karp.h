// The optimal tour from a start through every marble (an open path, no return), by the
// Held–Karp dynamic programme over subsets: O(2ⁿ n²) time, O(2ⁿ n) memory, exact for
// n ≤ 20 (about 100 MB at 20). The lower bound a mission's search-and-collect time is
// compared with, at the robot's top speed.
#pragma once

#include <vector>

#include "common/geometry.h"
#include "common/grid_map.h"
#include "planning/oracle.h"

namespace marblebot::planning {

struct Tour {
  std::vector<int> order;  // the visiting order of nodes 1..n (node 0 is the start)
  double length = 0.0;     // m; +infinity when some node is unreachable
};

inline constexpr int kHeldKarpMaxNodes = 20;

// dist: (n+1)×(n+1) row-major, node 0 the start; asymmetric allowed. n ≤ 20 (throws
// std::invalid_argument beyond).
Tour heldKarp(const std::vector<std::vector<double>>& dist);
// The same by trying every order (n! · n): the test's reference for small n.
Tour bruteForceTour(const std::vector<std::vector<double>>& dist);

struct OracleTour {
  Tour tour;
  std::vector<std::vector<double>> dist;  // the oracle's path lengths it was solved on
  double time = 0.0;                      // s at top_speed
};
// The optimal tour from `start` through `marbles` on the oracle's path lengths, and its
// time at `top_speed` (m/s). Unreachable marbles make the length infinite.
OracleTour oracleTour(const Oracle& oracle, const Vec2& start, const std::vector<Vec2>& marbles,
                      double top_speed);

}  // namespace marblebot::planning
