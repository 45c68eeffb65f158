#include "planning/smoothing.h"

#include <algorithm>

namespace marblebot::planning {

namespace {
constexpr std::size_t kGiveUpAfter = 60;  // path points past the last visible one
}  // namespace

std::vector<Vec2> shortcutPath(const Brushfire& brushfire, const std::vector<Vec2>& path,
                               double cap) {
  if (path.size() <= 2) return path;
  std::vector<Vec2> out{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    // Extend the segment from path[i] while it keeps its clearance bound; the bound is the
    // original path's own clearance over i..j, so it can only fall as j grows.
    double original = std::min(cap, brushfire.at(path[i]));
    std::size_t best = i + 1;
    for (std::size_t j = i + 1; j < path.size(); ++j) {
      original = std::min(original, brushfire.at(path[j]));
      if (brushfire.segmentClear(path[i], path[j], original)) {
        best = j;
      } else if (j - best > kGiveUpAfter) {
        break;  // long blocked: a later point in view again is rare and costs O(n²)
      }
    }
    out.push_back(path[best]);
    i = best;
  }
  return out;
}

}  // namespace marblebot::planning
