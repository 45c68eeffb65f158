#include "planning/segmentation.h"

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <opencv2/imgproc.hpp>
#include <queue>

#include "common/grid_steps.h"

namespace marblebot::planning {
namespace {

// One threshold of the sweep: the seeds it gives (CV_32S labels 1..count, 0 elsewhere).
struct SeedSet {
  cv::Mat labels;
  int count = 0;
  double threshold = 0.0;
};

// The parts of the free space farther than `threshold` from every wall, keeping only
// those of plausible area (the rest are corners, or whole floors that did not split).
SeedSet seedsAt(const cv::Mat& clearance, double threshold, double cell_area,
                const SegmentationParams& params) {
  const cv::Mat beyond = clearance > threshold;
  cv::Mat components, stats, centroids;
  const int n = cv::connectedComponentsWithStats(beyond, components, stats, centroids, 8, CV_32S);
  std::vector<int> renumber(static_cast<std::size_t>(n), 0);
  SeedSet seeds;
  seeds.threshold = threshold;
  for (int c = 1; c < n; ++c) {
    const double area = stats.at<int>(c, cv::CC_STAT_AREA) * cell_area;
    if (area >= params.min_seed_area && area <= params.max_seed_area) {
      renumber[static_cast<std::size_t>(c)] = ++seeds.count;
    }
  }
  seeds.labels = cv::Mat(components.size(), CV_32S, cv::Scalar(0));
  components.forEach<int>([&](int& c, const int* pos) {
    seeds.labels.at<int>(pos[0], pos[1]) = renumber[static_cast<std::size_t>(c)];
  });
  return seeds;
}

// The sweep: the threshold with the most seeds wins; among equals the lowest, whose seeds
// are the largest and so the surest of their rooms' shape.
SeedSet bestSeeds(const cv::Mat& clearance, double cell_area, const SegmentationParams& params) {
  SeedSet best;
  const int steps = static_cast<int>(
      std::floor((params.max_threshold - params.min_threshold) / params.threshold_step + 1e-9));
  for (int i = 0; i <= steps; ++i) {
    const double t = params.min_threshold + i * params.threshold_step;
    SeedSet seeds = seedsAt(clearance, t, cell_area, params);
    if (seeds.count > best.count) best = std::move(seeds);
  }
  return best;
}

// Grows the seeds over the free cells by a geodesic wavefront (8-neighbour Dijkstra), so
// two rooms meet where their fronts do: in the doorway between their seeds.
void growSeeds(cv::Mat& labels, const cv::Mat& free_mask) {
  struct Front {
    double distance;
    int row, col;
    bool operator>(const Front& o) const { return distance > o.distance; }
  };
  cv::Mat distance(labels.size(), CV_64F, cv::Scalar(std::numeric_limits<double>::infinity()));
  std::priority_queue<Front, std::vector<Front>, std::greater<>> queue;
  for (int r = 0; r < labels.rows; ++r) {
    for (int c = 0; c < labels.cols; ++c) {
      if (labels.at<int>(r, c) > 0) {
        distance.at<double>(r, c) = 0.0;
        queue.push({0.0, r, c});
      }
    }
  }
  // North, south, west, east, then the diagonals: the order the fronts were first grown in
  // (it breaks ties between equal distances, so the rooms of the committed maps depend on it).
  static constexpr std::array<GridStep, 8> kGrowSteps = {{{0, -1, false},
                                                          {0, 1, false},
                                                          {-1, 0, false},
                                                          {1, 0, false},
                                                          {-1, -1, true},
                                                          {1, -1, true},
                                                          {-1, 1, true},
                                                          {1, 1, true}}};
  while (!queue.empty()) {
    const Front f = queue.top();
    queue.pop();
    if (f.distance > distance.at<double>(f.row, f.col)) continue;
    const int label = labels.at<int>(f.row, f.col);
    for (const GridStep& move : kGrowSteps) {
      const int r = f.row + move.dr, c = f.col + move.dc;
      if (r < 0 || c < 0 || r >= labels.rows || c >= labels.cols) continue;
      if (!free_mask.at<std::uint8_t>(r, c)) continue;
      const double d = f.distance + (move.diagonal ? M_SQRT2 : 1.0);
      if (d < distance.at<double>(r, c)) {
        distance.at<double>(r, c) = d;
        labels.at<int>(r, c) = label;
        queue.push({d, r, c});
      }
    }
  }
}

// Furniture is box-like: its bounding box at most this much longer than wide.
constexpr double kMaxFurnitureAspect = 2.5;

// Clearance in metres over a floor mask, as common/clearance.h measures it (distance from
// a cell's centre to the nearest non-floor cell's edge; outside the image is wall).
cv::Mat floorClearance(const cv::Mat& floor, double resolution) {
  cv::Mat padded;
  cv::copyMakeBorder(floor, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat distance;
  cv::distanceTransform(padded, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  cv::Mat clearance = distance(cv::Rect(1, 1, floor.cols, floor.rows)).clone();
  const float res = static_cast<float>(resolution);
  clearance.forEach<float>([&](float& d, const int*) { d = d > 0.f ? (d - 0.5f) * res : 0.f; });
  return clearance;
}

}  // namespace

// planning/segmentation.h says what counts as furniture.
cv::Mat floorMask(const cv::Mat& free_mask, double cell_area, double max_furniture_area) {
  cv::Mat blocked = free_mask == 0, parts, stats, centroids;
  const int n = cv::connectedComponentsWithStats(blocked, parts, stats, centroids, 8, CV_32S);
  std::vector<std::uint8_t> furniture(static_cast<std::size_t>(n), 0);
  for (int c = 1; c < n; ++c) {
    const int x = stats.at<int>(c, cv::CC_STAT_LEFT), y = stats.at<int>(c, cv::CC_STAT_TOP);
    const int w = stats.at<int>(c, cv::CC_STAT_WIDTH), h = stats.at<int>(c, cv::CC_STAT_HEIGHT);
    const int cells = stats.at<int>(c, cv::CC_STAT_AREA);
    const bool inside = x > 0 && y > 0 && x + w < free_mask.cols && y + h < free_mask.rows;
    // Compact (a box, not an L or T of wall) and stubby (not a stretch of wall).
    const bool compact =
        2 * cells >= w * h && std::max(w, h) <= kMaxFurnitureAspect * std::min(w, h);
    furniture[c] = inside && compact && cells * cell_area <= max_furniture_area;
  }
  cv::Mat floor = free_mask.clone();
  parts.forEach<int>([&](const int& c, const int* pos) {
    if (furniture[static_cast<std::size_t>(c)]) floor.at<std::uint8_t>(pos[0], pos[1]) = 1;
  });
  return floor;
}

// planning/segmentation.h says what it promises; ties go to the lower label because
// `shared` is ordered by label and only a longer boundary replaces the best.
int mergeSmallRooms(cv::Mat& labels, int count, int min_cells) {
  std::vector<bool> island(static_cast<std::size_t>(count) + 1, false);
  for (;;) {
    std::vector<int> cells(static_cast<std::size_t>(count) + 1, 0);
    for (int r = 0; r < labels.rows; ++r) {
      for (int c = 0; c < labels.cols; ++c) ++cells[static_cast<std::size_t>(labels.at<int>(r, c))];
    }
    int smallest = 0;
    for (int l = 1; l <= count; ++l) {
      if (cells[l] > 0 && cells[l] < min_cells && !island[l] &&
          (smallest == 0 || cells[l] < cells[smallest])) {
        smallest = l;
      }
    }
    if (smallest == 0) break;
    std::map<int, int> shared;  // neighbour label -> boundary length
    for (int r = 0; r < labels.rows; ++r) {
      for (int c = 0; c < labels.cols; ++c) {
        if (labels.at<int>(r, c) != smallest) continue;
        for (const GridStep& side : kSideSteps) {
          const int nr = r + side.dr, nc = c + side.dc;
          if (nr < 0 || nc < 0 || nr >= labels.rows || nc >= labels.cols) continue;
          const int other = labels.at<int>(nr, nc);
          if (other > 0 && other != smallest) ++shared[other];
        }
      }
    }
    int into = 0, longest = 0;
    for (const auto& [other, length] : shared) {
      if (length > longest) into = other, longest = length;
    }
    if (into == 0) {  // an island: a room of its own however small
      island[static_cast<std::size_t>(smallest)] = true;
      continue;
    }
    labels.setTo(into, labels == smallest);
  }
  // Renumber densely in image order, so labels do not depend on the seeds' numbering.
  std::map<int, int> renumber;
  int next = 0;
  for (int r = 0; r < labels.rows; ++r) {
    for (int c = 0; c < labels.cols; ++c) {
      int& l = labels.at<int>(r, c);
      if (l == 0) continue;
      auto [it, inserted] = renumber.emplace(l, next + 1);
      if (inserted) ++next;
      l = it->second;
    }
  }
  return next;
}

Segmentation segmentRooms(const GridMap& grid, const SegmentationParams& params) {
  Segmentation out;
  const double cell_area = grid.resolution() * grid.resolution();
  cv::Mat free_mask(grid.height(), grid.width(), CV_8U, cv::Scalar(0));
  for (int r = 0; r < grid.height(); ++r) {
    for (int c = 0; c < grid.width(); ++c) {
      free_mask.at<std::uint8_t>(r, c) = grid.at(Pixel{c, r}) == Cell::kFree ? 1 : 0;
    }
  }
  const cv::Mat clearance =
      floorClearance(floorMask(free_mask, cell_area, params.max_furniture_area), grid.resolution());
  SeedSet seeds = bestSeeds(clearance, cell_area, params);
  out.threshold = seeds.threshold;
  out.seeds = seeds.count;
  // The seeds come from the floor with furniture seen through: a pillar inside a seed is
  // not floor, and keeps label 0 as every non-free cell does.
  seeds.labels.setTo(0, free_mask == 0);
  out.seed_labels = seeds.labels.clone();
  out.labels = seeds.labels;
  if (seeds.count == 0) {
    out.labels = cv::Mat(grid.height(), grid.width(), CV_32S, cv::Scalar(0));
    return out;
  }
  growSeeds(out.labels, free_mask);
  const int min_cells = static_cast<int>(std::ceil(params.min_room_area / cell_area));
  out.rooms = mergeSmallRooms(out.labels, seeds.count, min_cells);
  return out;
}

}  // namespace marblebot::planning
