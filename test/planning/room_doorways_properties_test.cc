// Doorways (planning/room_doorways.h) on drawn label images against the definition written
// out plainly: the boundary of two rooms is both cells of every 4-neighbour pair labelled
// with the two; each 8-connected stretch of it is one doorway, at its cells' mean, as wide
// as the longer side of its bounding box; the list is ordered by rooms, then north to
// south, then west to east. The images are small and crowded with rooms, and rooms run to
// every edge of the image.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <tuple>
#include <vector>

#include "common/rng.h"
#include "planning/room_doorways.h"
#include "test/planning/room_test_support.h"

namespace marblebot::planning {
namespace {

struct Stretch {
  int room_a, room_b;
  double row_mean, col_mean;
  int width_cells;
};

// The definition: per pair, flood-fill the boundary cells (8 neighbours).
std::vector<Stretch> plainDoorways(const cv::Mat& labels) {
  std::map<std::pair<int, int>, std::vector<std::vector<bool>>> boundary;
  const int rows = labels.rows, cols = labels.cols;
  auto mark = [&](int r0, int c0, int r1, int c1) {
    const int a = labels.at<int>(r0, c0), b = labels.at<int>(r1, c1);
    if (a == 0 || b == 0 || a == b) return;
    auto& m = boundary[{std::min(a, b), std::max(a, b)}];
    if (m.empty()) m.assign(rows, std::vector<bool>(cols, false));
    m[r0][c0] = m[r1][c1] = true;
  };
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      if (c + 1 < cols) mark(r, c, r, c + 1);
      if (r + 1 < rows) mark(r, c, r + 1, c);
    }
  }
  std::vector<Stretch> out;
  for (auto& [pair, m] : boundary) {
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) {
        if (!m[r][c]) continue;
        std::vector<std::pair<int, int>> stack{{r, c}}, cells;
        m[r][c] = false;
        while (!stack.empty()) {
          const auto [y, x] = stack.back();
          stack.pop_back();
          cells.push_back({y, x});
          for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
              const int ny = y + dy, nx = x + dx;
              if (ny < 0 || nx < 0 || ny >= rows || nx >= cols || !m[ny][nx]) continue;
              m[ny][nx] = false;
              stack.push_back({ny, nx});
            }
          }
        }
        double row_sum = 0, col_sum = 0;
        int r_lo = rows, r_hi = -1, c_lo = cols, c_hi = -1;
        for (const auto& [y, x] : cells) {
          row_sum += y, col_sum += x;
          r_lo = std::min(r_lo, y), r_hi = std::max(r_hi, y);
          c_lo = std::min(c_lo, x), c_hi = std::max(c_hi, x);
        }
        const double n = static_cast<double>(cells.size());
        out.push_back({pair.first, pair.second, row_sum / n, col_sum / n,
                       std::max(r_hi - r_lo + 1, c_hi - c_lo + 1)});
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const Stretch& x, const Stretch& y) {
    return std::tie(x.room_a, x.room_b, x.row_mean, x.col_mean) <
           std::tie(y.room_a, y.room_b, y.row_mean, y.col_mean);
  });
  return out;
}

TEST(DrawnLabels, DoorwaysAreTheBoundarysStretchesInOrder) {
  std::mt19937_64 rng(20261224);
  int doorways = 0, several_per_pair = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int w = 3 + static_cast<int>(uniformIndex(rng, 20));
    const int h = 3 + static_cast<int>(uniformIndex(rng, 20));
    const int rooms = 2 + trial % 5;
    const cv::Mat labels = testing::paintedLabels(rng, w, h, rooms, 3 * rooms, 0.08);
    const double res = 0.1 + 0.1 * (trial % 3);
    const Vec2 origin(uniform01(rng) - 0.5, uniform01(rng) - 0.5);
    const GridMap grid(w, h, res, origin, std::vector<Cell>(w * h, Cell::kFree));
    const std::vector<Doorway> found = findDoorways(labels, grid);
    const std::vector<Stretch> expected = plainDoorways(labels);
    ASSERT_EQ(found.size(), expected.size()) << "trial " << trial;
    const Vec2 first_cell = grid.pixelCentre(Pixel{0, 0});
    for (std::size_t i = 0; i < found.size(); ++i) {
      const Stretch& e = expected[i];
      EXPECT_EQ(found[i].room_a, e.room_a) << "trial " << trial << ", doorway " << i;
      EXPECT_EQ(found[i].room_b, e.room_b) << "trial " << trial << ", doorway " << i;
      EXPECT_NEAR(found[i].position.x(), first_cell.x() + e.col_mean * res, 1e-9)
          << "trial " << trial << ", doorway " << i;
      EXPECT_NEAR(found[i].position.y(), first_cell.y() - e.row_mean * res, 1e-9)
          << "trial " << trial << ", doorway " << i;
      EXPECT_NEAR(found[i].width, e.width_cells * res, 1e-9) << "trial " << trial;
      several_per_pair +=
          i > 0 && found[i - 1].room_a == e.room_a && found[i - 1].room_b == e.room_b;
    }
    doorways += static_cast<int>(found.size());
  }
  EXPECT_GT(doorways, 300);         // the draw makes boundaries,
  EXPECT_GT(several_per_pair, 50);  // often broken into several stretches per pair
}

}  // namespace
}  // namespace marblebot::planning
