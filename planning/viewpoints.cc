#include "planning/viewpoints.h"

#include <algorithm>
#include <cmath>

#include "common/clearance.h"

namespace marblebot::planning {
namespace {

// Cells of the room seen from `at`, ascending: an all-round cast filtered to the room's
// cells. Every ray passes the cells near `at`, so a cast names some cells dozens of times:
// `marked` (all zero between calls) keeps each once, and only the distinct cells are
// sorted (sorting every sample was most of the cost of entering a room).
std::vector<int> roomCellsInView(const GridMap& grid, const std::vector<std::uint8_t>& in_room,
                                 const Vec2& at, const ViewpointConfig& config,
                                 std::vector<std::uint8_t>& marked) {
  std::vector<int> sees;
  castVisible(grid, at, 0.0, 2.0 * M_PI, config.range, config.ray_step, [&](int index) {
    const auto i = static_cast<std::size_t>(index);
    if (!in_room[i] || marked[i]) return;
    marked[i] = 1;
    sees.push_back(index);
  });
  for (const int index : sees) marked[static_cast<std::size_t>(index)] = 0;
  std::sort(sees.begin(), sees.end());
  return sees;
}

}  // namespace

RoomViews roomViews(const GridMap& grid, const cv::Mat& clearance, int label,
                    const std::vector<Pixel>& cells, const Vec2& fallback,
                    const ViewpointConfig& config) {
  RoomViews views;
  views.label = label;
  std::vector<std::uint8_t> in_room(grid.cells().size(), 0), marked(grid.cells().size(), 0);
  for (const Pixel& p : cells) {
    const int index = p.row * grid.width() + p.col;
    in_room[static_cast<std::size_t>(index)] = 1;
    views.cells.push_back(index);
  }
  std::sort(views.cells.begin(), views.cells.end());
  // A lattice of pitch `spacing` in cells, anchored at the grid origin so that it does
  // not depend on the order of the cells.
  const int pitch = std::max(1, static_cast<int>(std::lround(config.spacing / grid.resolution())));
  for (const Pixel& p : cells) {
    if (p.col % pitch != pitch / 2 || p.row % pitch != pitch / 2) continue;
    const Vec2 at = grid.pixelCentre(p);
    if (clearanceAt(clearance, grid, at) < config.min_clearance) continue;
    views.candidates.push_back({at, roomCellsInView(grid, in_room, at, config, marked)});
  }
  if (views.candidates.empty()) {
    views.candidates.push_back(
        {fallback, roomCellsInView(grid, in_room, fallback, config, marked)});
  }
  return views;
}

int unseenGain(const Viewpoint& view, const SeenGrid& seen) {
  return static_cast<int>(
      std::count_if(view.sees.begin(), view.sees.end(), [&](int i) { return !seen.seen(i); }));
}

int nextViewpointIndex(const RoomViews& views, const std::vector<bool>& used, const SeenGrid& seen,
                       const Vec2& robot, int min_gain) {
  int best = -1;
  double best_score = 0.0;
  for (std::size_t c = 0; c < views.candidates.size(); ++c) {
    if (used[c]) continue;
    const Viewpoint& v = views.candidates[c];
    const int gain = unseenGain(v, seen);
    if (gain < min_gain) continue;
    const double score = gain / ((v.position - robot).norm() + 2.0);
    if (score > best_score) best = static_cast<int>(c), best_score = score;
  }
  return best;
}

std::vector<int> greedyCover(const RoomViews& views, const SeenGrid& seen, double target) {
  std::vector<std::uint8_t> covered(seen.grid().cells().size(), 0);
  std::size_t n_covered = 0;
  for (int i : views.cells) {
    if (seen.seen(i)) {
      covered[static_cast<std::size_t>(i)] = 1;
      ++n_covered;
    }
  }
  const double need = target * static_cast<double>(views.cells.size());
  std::vector<int> chosen;
  std::vector<bool> used(views.candidates.size(), false);
  while (static_cast<double>(n_covered) < need) {
    int best = -1, best_gain = 0;
    for (std::size_t c = 0; c < views.candidates.size(); ++c) {
      if (used[c]) continue;
      int gain = 0;
      for (int i : views.candidates[c].sees) gain += covered[static_cast<std::size_t>(i)] ? 0 : 1;
      if (gain > best_gain) best = static_cast<int>(c), best_gain = gain;
    }
    if (best < 0) break;
    used[static_cast<std::size_t>(best)] = true;
    chosen.push_back(best);
    for (int i : views.candidates[static_cast<std::size_t>(best)].sees) {
      if (!covered[static_cast<std::size_t>(i)])
        covered[static_cast<std::size_t>(i)] = 1, ++n_covered;
    }
  }
  return chosen;
}

}  // namespace marblebot::planning
