// Room segmentation on drawn buildings: what must hold of every segmentation, whatever the
// floor plan. Each building is a grid of rectangular rooms 4–9 m a side, walls 0.2 m thick,
// joined by doorways 1–1.8 m wide (a spanning tree of them, and some more), some rooms with
// a pillar; the truth is the rooms' rectangles. A third of them have no outer walls: their
// floor reaches the image's edges. The segmentation must find each room as one
// region, label every floor cell and nothing else, and number its rooms in image order; with
// no merging, every cell goes to a seed nearest to it along the floor.
#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <opencv2/imgproc.hpp>
#include <queue>
#include <random>
#include <set>

#include "common/rng.h"
#include "planning/segmentation.h"
#include "test/planning/room_test_support.h"

namespace marblebot::planning {
namespace {

struct Building {
  cv::Mat map;     // CV_8U, 255 free, 0 wall
  cv::Mat labels;  // CV_32S, room 1..rooms on their floor, 0 on walls and in doorways
  int rooms = 0;
};

int draw(std::mt19937_64& rng, int lo, int hi) {  // in [lo, hi]
  return lo + static_cast<int>(uniformIndex(rng, static_cast<std::uint64_t>(hi - lo + 1)));
}

// A doorway of `width` cells through the wall [from, from + 2) between two rooms, placed
// at random along the span [lo, hi) the two rooms share, clear of its ends.
int doorStart(std::mt19937_64& rng, int lo, int hi, int width) {
  return draw(rng, lo + 5, hi - 5 - width);
}

// With `open_edges` the outer walls and the outside are cropped off: the rooms' floor runs
// to the image's first and last rows and columns (outside the image is wall).
Building drawBuilding(std::uint64_t seed, bool open_edges) {
  std::mt19937_64 rng(seed);
  const int nx = draw(rng, 2, 3), ny = draw(rng, 1, 3);
  std::vector<int> widths(nx), heights(ny);  // interior sizes, cells (0.1 m)
  for (int& w : widths) w = draw(rng, 40, 90);
  for (int& h : heights) h = draw(rng, 40, 80);
  // Cell x0[i] is the first interior column of room column i; walls are 2 cells, and one
  // cell of outside surrounds the building.
  std::vector<int> x0(nx), y0(ny);
  int x = 3, y = 3;
  for (int i = 0; i < nx; ++i) x0[i] = x, x += widths[i] + 2;
  for (int j = 0; j < ny; ++j) y0[j] = y, y += heights[j] + 2;
  Building b;
  b.map = cv::Mat(y + 1, x + 1, CV_8U, cv::Scalar(0));
  b.labels = cv::Mat(b.map.size(), CV_32S, cv::Scalar(0));
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const cv::Rect room(x0[i], y0[j], widths[i], heights[j]);
      b.map(room).setTo(255);
      b.labels(room).setTo(++b.rooms);
      if (uniform01(rng) < 0.4) {  // a pillar of 0.4–0.8 m somewhere inside, off the walls
        const int side = draw(rng, 4, 8);
        const int px = draw(rng, room.x + 15, room.x + room.width - 15 - side);
        const int py = draw(rng, room.y + 15, room.y + room.height - 15 - side);
        b.map(cv::Rect(px, py, side, side)).setTo(0);
        b.labels(cv::Rect(px, py, side, side)).setTo(0);
      }
    }
  }
  // Doorways: every room to its east neighbour in each row, and one north–south doorway
  // per pair of rows (so the building is connected), plus the other north–south pairs at
  // random.
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i + 1 < nx; ++i) {
      const int width = draw(rng, 10, 18);
      const int start = doorStart(rng, y0[j], y0[j] + heights[j], width);
      b.map(cv::Rect(x0[i] + widths[i], start, 2, width)).setTo(255);
    }
  }
  for (int j = 0; j + 1 < ny; ++j) {
    const int always = draw(rng, 0, nx - 1);
    for (int i = 0; i < nx; ++i) {
      if (i != always && uniform01(rng) < 0.5) continue;
      const int width = draw(rng, 10, 18);
      const int start = doorStart(rng, x0[i], x0[i] + widths[i], width);
      b.map(cv::Rect(start, y0[j] + heights[j], width, 2)).setTo(255);
    }
  }
  if (open_edges) {
    const cv::Rect inside(3, 3, x - 2 - 3, y - 2 - 3);
    b.map = b.map(inside).clone();
    b.labels = b.labels(inside).clone();
  }
  return b;
}

// The first kWalledBuildings have an outside all round; the rest have open edges.
constexpr int kWalledBuildings = 24, kBuildings = 36;

class DrawnBuilding : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    building_ = drawBuilding(streamSeed(20261224, static_cast<std::uint64_t>(GetParam())),
                             GetParam() >= kWalledBuildings);
    grid_ = testing::gridFromImage(building_.map);
  }
  Building building_;
  GridMap grid_ = GridMap(1, 1, 0.1, Vec2::Zero(), {Cell::kOccupied});
};

TEST_P(DrawnBuilding, FindsEachRoomAsOneRegion) {
  const Segmentation seg = segmentRooms(grid_);
  ASSERT_EQ(seg.rooms, building_.rooms);
  const SegmentationScore score = scoreSegmentation(seg.labels, building_.labels);
  for (const auto& entry : score.recall) EXPECT_GE(entry.value, 0.9) << "room " << entry.label;
  for (const auto& entry : score.precision) {
    EXPECT_GE(entry.value, 0.9) << "segment " << entry.label;
  }
  // One room, one segment: no two true rooms are matched best by the same segment.
  std::set<int> matched;
  for (const auto& entry : score.recall) matched.insert(entry.best_match);
  EXPECT_EQ(static_cast<int>(matched.size()), building_.rooms);
}

TEST_P(DrawnBuilding, LabelsEveryFloorCellAndNothingElse) {
  const Segmentation seg = segmentRooms(grid_);
  ASSERT_EQ(seg.labels.size(), building_.map.size());
  ASSERT_EQ(seg.labels.type(), CV_32S);
  for (int r = 0; r < seg.labels.rows; ++r) {
    for (int c = 0; c < seg.labels.cols; ++c) {
      const int label = seg.labels.at<int>(r, c);
      const bool free = building_.map.at<std::uint8_t>(r, c) == 255;
      ASSERT_EQ(label > 0, free) << "cell (" << c << ", " << r << ")";
      ASSERT_LE(label, seg.rooms);
    }
  }
}

TEST_P(DrawnBuilding, NumbersTheRoomsByTheirFirstCellInImageOrder) {
  const Segmentation seg = segmentRooms(grid_);
  int seen = 0;
  for (int r = 0; r < seg.labels.rows; ++r) {
    for (int c = 0; c < seg.labels.cols; ++c) {
      const int label = seg.labels.at<int>(r, c);
      if (label > seen) {
        ASSERT_EQ(label, seen + 1) << "cell (" << c << ", " << r << ")";
        seen = label;
      }
    }
  }
  EXPECT_EQ(seen, seg.rooms);
}

TEST_P(DrawnBuilding, EachRoomIsOneConnectedRegion) {
  const Segmentation seg = segmentRooms(grid_);
  for (int label = 1; label <= seg.rooms; ++label) {
    cv::Mat parts;
    const int n = cv::connectedComponents(seg.labels == label, parts, 8, CV_32S);
    EXPECT_EQ(n, 2) << "room " << label << " is in " << n - 1 << " parts";
  }
}

// Multi-source Dijkstra over the free cells (8 neighbours, diagonal √2): each cell's
// distance along the floor to the nearest seed cell.
cv::Mat floorDistance(const cv::Mat& seeds, const cv::Mat& free) {
  cv::Mat d(seeds.size(), CV_64F, cv::Scalar(std::numeric_limits<double>::infinity()));
  using Item = std::pair<double, cv::Point>;
  auto later = [](const Item& a, const Item& b) { return a.first > b.first; };
  std::priority_queue<Item, std::vector<Item>, decltype(later)> queue(later);
  for (int r = 0; r < seeds.rows; ++r) {
    for (int c = 0; c < seeds.cols; ++c) {
      if (seeds.at<int>(r, c) > 0) d.at<double>(r, c) = 0.0, queue.push({0.0, {c, r}});
    }
  }
  while (!queue.empty()) {
    const auto [dist, p] = queue.top();
    queue.pop();
    if (dist > d.at<double>(p)) continue;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const cv::Point q(p.x + dx, p.y + dy);
        if ((dx == 0 && dy == 0) || !cv::Rect(0, 0, free.cols, free.rows).contains(q)) continue;
        if (free.at<std::uint8_t>(q) != 255) continue;
        const double nd = dist + (dx != 0 && dy != 0 ? M_SQRT2 : 1.0);
        if (nd < d.at<double>(q)) d.at<double>(q) = nd, queue.push({nd, q});
      }
    }
  }
  return d;
}

TEST_P(DrawnBuilding, WithNoMergingEachCellGoesToASeedNearestAlongTheFloor) {
  SegmentationParams params;
  params.min_room_area = 0.0;  // nothing merged: the rooms are the grown seeds
  const Segmentation seg = segmentRooms(grid_, params);
  ASSERT_EQ(seg.rooms, seg.seeds);
  const cv::Mat nearest = floorDistance(seg.seed_labels, building_.map);
  for (int label = 1; label <= seg.rooms; ++label) {
    // The seed cells that grew into this room (each seed keeps its cells as it grows).
    cv::Mat own(seg.labels.size(), CV_32S, cv::Scalar(0));
    own.setTo(1, (seg.seed_labels > 0) & (seg.labels == label));
    ASSERT_GT(cv::countNonZero(own), 0) << "room " << label << " has no seed";
    const cv::Mat to_own = floorDistance(own, building_.map);
    for (int r = 0; r < seg.labels.rows; ++r) {
      for (int c = 0; c < seg.labels.cols; ++c) {
        if (seg.labels.at<int>(r, c) != label) continue;
        ASSERT_NEAR(to_own.at<double>(r, c), nearest.at<double>(r, c), 1e-9)
            << "cell (" << c << ", " << r << ") of room " << label;
      }
    }
  }
}

// What the merge promises, on drawn label images: walls stay walls and rooms stay rooms;
// each room goes whole into one room; two rooms of min_cells or more never merge; a room
// left below min_cells touches no other room; the result is numbered 1..n in image order.
TEST(MergeSmallRooms, DrawnLabelImages) {
  std::mt19937_64 rng(20261224);
  int merged = 0, islands = 0;
  for (int trial = 0; trial < 80; ++trial) {
    const int w = draw(rng, 4, 30), h = draw(rng, 4, 30), count = draw(rng, 2, 9);
    const cv::Mat before = testing::paintedLabels(rng, w, h, count, 2 * count, 0.05);
    const int min_cells = draw(rng, 2, 60);
    cv::Mat after = before.clone();
    const int n = mergeSmallRooms(after, count, min_cells);
    std::map<int, int> size_before, size_after;
    std::map<int, std::set<int>> went_to;  // input label -> output labels
    for (int r = 0; r < h; ++r) {
      for (int c = 0; c < w; ++c) {
        const int a = before.at<int>(r, c), b = after.at<int>(r, c);
        ASSERT_EQ(a == 0, b == 0) << "trial " << trial << " cell " << c << ", " << r;
        if (a == 0) continue;
        ++size_before[a], ++size_after[b];
        went_to[a].insert(b);
      }
    }
    std::map<int, int> big_inputs;  // output label -> input labels of min_cells or more
    for (const auto& [label, outputs] : went_to) {
      ASSERT_EQ(outputs.size(), 1u) << "trial " << trial << ": room " << label << " split";
      if (size_before[label] >= min_cells) ++big_inputs[*outputs.begin()];
    }
    for (const auto& [label, k] : big_inputs) {
      EXPECT_LE(k, 1) << "trial " << trial << ": two large rooms merged into " << label;
    }
    merged += static_cast<int>(size_before.size() - size_after.size());
    for (const auto& [label, size] : size_after) {
      if (size >= min_cells) continue;
      ++islands;
      for (int r = 0; r < h; ++r) {
        for (int c = 0; c < w; ++c) {
          if (after.at<int>(r, c) != label) continue;
          for (const auto& [dr, dc] : {std::pair{0, 1}, {1, 0}, {0, -1}, {-1, 0}}) {
            const int nr = r + dr, nc = c + dc;
            if (nr < 0 || nc < 0 || nr >= h || nc >= w) continue;
            const int other = after.at<int>(nr, nc);
            EXPECT_TRUE(other == 0 || other == label)
                << "trial " << trial << ": room " << label << " of " << size
                << " cells left beside room " << other;
          }
        }
      }
    }
    int seen = 0;
    for (int r = 0; r < h; ++r) {
      for (int c = 0; c < w; ++c) {
        const int label = after.at<int>(r, c);
        if (label <= seen) continue;
        ASSERT_EQ(label, seen + 1) << "trial " << trial;
        seen = label;
      }
    }
    EXPECT_EQ(seen, n) << "trial " << trial;
  }
  EXPECT_GT(merged, 50);  // the draws merge rooms,
  EXPECT_GT(islands, 5);  // and leave some small rooms alone
}

// A small room between two large ones goes to the one it shares more boundary with:
// 3 cells with the west room, 5 with the east one; on a tie, to the lower label.
TEST(MergeSmallRooms, IntoTheLongestSharedBoundary) {
  cv::Mat labels(5, 12, CV_32S, cv::Scalar(0));
  labels(cv::Rect(0, 0, 5, 5)).setTo(1);
  labels(cv::Rect(7, 0, 5, 5)).setTo(2);
  labels(cv::Rect(5, 0, 2, 5)).setTo(3);         // the small room, 2 × 5
  labels(cv::Rect(4, 0, 1, 2)).setTo(0);         // a wall cuts the west boundary to 3 cells
  ASSERT_EQ(mergeSmallRooms(labels, 3, 20), 2);  // rooms 1 and 2 have 23 and 25 cells
  EXPECT_EQ(labels.at<int>(2, 5), labels.at<int>(2, 8));
  EXPECT_NE(labels.at<int>(2, 5), labels.at<int>(2, 0));
  // Equal boundaries (5 and 5): the lower label, here the west room.
  labels.setTo(0);
  labels(cv::Rect(0, 0, 5, 5)).setTo(1);
  labels(cv::Rect(7, 0, 5, 5)).setTo(2);
  labels(cv::Rect(5, 0, 2, 5)).setTo(3);
  ASSERT_EQ(mergeSmallRooms(labels, 3, 20), 2);
  EXPECT_EQ(labels.at<int>(2, 5), labels.at<int>(2, 0));
}

INSTANTIATE_TEST_SUITE_P(Seeds, DrawnBuilding, ::testing::Range(0, kBuildings));

}  // namespace
}  // namespace marblebot::planning
