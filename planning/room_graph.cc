#include "planning/room_graph.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "common/clearance.h"
#include "common/input_error.h"
#include "planning/room_doorways.h"
#include "planning/room_paths.h"

namespace marblebot::planning {

// Fills a RoomGraph in, step by step (the class keeps its members private so a graph
// can only be built whole).
struct RoomGraphBuilder {
  static RoomGraph build(const GridMap& grid, const cv::Mat& labels, RoomSource source,
                         const RoomGraphOptions& options);
  static void summariseRooms(RoomGraph& g, const cv::Mat& clearance);
  static void measurePaths(RoomGraph& g, const cv::Mat& clearance);
};

namespace {

// Nearest-neighbour upsampling by an integer factor: each cell becomes factor × factor
// cells of the same state; the origin (lower-left corner) stays where it was.
GridMap upsample(const GridMap& grid, int factor) {
  const int w = grid.width() * factor, h = grid.height() * factor;
  std::vector<Cell> cells(static_cast<std::size_t>(w) * h);
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      cells[static_cast<std::size_t>(r) * w + c] = grid.at(Pixel{c / factor, r / factor});
    }
  }
  return GridMap(w, h, grid.resolution() / factor, grid.origin(), std::move(cells));
}

int upsampleFactor(const GridMap& grid, double max_resolution) {
  if (max_resolution <= 0.0 || grid.resolution() <= max_resolution) return 1;
  return static_cast<int>(std::ceil(grid.resolution() / max_resolution - 1e-9));
}

// Labels as CV_32S on the grid, 0 wherever the cell is not free.
cv::Mat freeLabels(const GridMap& grid, const cv::Mat& labels) {
  cv::Mat out;
  labels.convertTo(out, CV_32S);
  for (int r = 0; r < grid.height(); ++r) {
    for (int c = 0; c < grid.width(); ++c) {
      if (grid.at(Pixel{c, r}) != Cell::kFree) out.at<int>(r, c) = 0;
    }
  }
  return out;
}

cv::Mat worldLabels(const World& world) {
  const auto& data = world.rooms.data();
  cv::Mat labels(world.grid.height(), world.grid.width(), CV_8U);
  std::copy(data.begin(), data.end(), labels.ptr<std::uint8_t>(0));
  return labels;
}

}  // namespace

RoomGraph RoomGraphBuilder::build(const GridMap& input_grid, const cv::Mat& input_labels,
                                  RoomSource source, const RoomGraphOptions& options) {
  if (input_labels.rows != input_grid.height() || input_labels.cols != input_grid.width()) {
    throw std::invalid_argument("room labels are " + std::to_string(input_labels.cols) + " x " +
                                std::to_string(input_labels.rows) + ", the map " +
                                std::to_string(input_grid.width()) + " x " +
                                std::to_string(input_grid.height()));
  }
  if (input_labels.type() != CV_8U && input_labels.type() != CV_32S) {
    throw std::invalid_argument("room labels must be CV_8U or CV_32S");
  }
  RoomGraph g;
  g.source_ = source;
  g.robot_radius_ = options.robot_radius;
  const int factor = upsampleFactor(input_grid, options.max_resolution);
  g.grid_ = factor == 1 ? input_grid : upsample(input_grid, factor);
  cv::Mat labels = input_labels;
  if (factor > 1) {
    cv::resize(input_labels, labels, cv::Size(), factor, factor, cv::INTER_NEAREST);
  }
  g.labels_ = freeLabels(g.grid_, labels);
  const cv::Mat clearance = clearanceMetres(g.grid_);
  summariseRooms(g, clearance);
  g.doorways_ = findDoorways(g.labels_, g.grid_);
  measurePaths(g, clearance);
  return g;
}

// Area, centroid and the clearest cell of each room (the first in image order among
// equals, so the choice is deterministic).
void RoomGraphBuilder::summariseRooms(RoomGraph& g, const cv::Mat& clearance) {
  struct Acc {
    long cells = 0;
    double sum_col = 0.0, sum_row = 0.0;
    Pixel best;
    float best_clearance = -1.f;
  };
  std::map<int, Acc> acc;
  for (int r = 0; r < g.labels_.rows; ++r) {
    for (int c = 0; c < g.labels_.cols; ++c) {
      const int label = g.labels_.at<int>(r, c);
      if (label == 0) continue;
      Acc& a = acc[label];
      ++a.cells;
      a.sum_col += c;
      a.sum_row += r;
      if (clearance.at<float>(r, c) > a.best_clearance) {
        a.best_clearance = clearance.at<float>(r, c);
        a.best = Pixel{c, r};
      }
    }
  }
  const double res = g.grid_.resolution();
  const Vec2 corner = g.grid_.pixelCentre(Pixel{0, 0});
  for (const auto& [label, a] : acc) {
    RoomInfo room;
    room.label = label;
    room.cells = static_cast<int>(a.cells);
    room.area = static_cast<double>(a.cells) * res * res;
    const double n = static_cast<double>(a.cells);
    room.centroid = corner + Vec2(a.sum_col / n * res, -a.sum_row / n * res);
    room.interior = g.grid_.pixelCentre(a.best);
    room.clearance = a.best_clearance;
    g.rooms_.push_back(room);
  }
}

// One Dijkstra per room to the rooms after it; the matrix is symmetric by construction.
void RoomGraphBuilder::measurePaths(RoomGraph& g, const cv::Mat& clearance) {
  const std::size_t n = g.rooms_.size();
  g.paths_.assign(n, std::vector<double>(n, kUnreachable));
  const cv::Mat passable = passableCells(clearance, g.robot_radius_);
  std::vector<Pixel> interior;
  for (const auto& room : g.rooms_) interior.push_back(g.grid_.worldToPixel(room.interior));
  for (std::size_t i = 0; i < n; ++i) {
    g.paths_[i][i] = 0.0;
    const std::vector<Pixel> targets(interior.begin() + static_cast<long>(i) + 1, interior.end());
    const auto lengths = pathLengthsFrom(passable, g.grid_.resolution(), interior[i], targets);
    for (std::size_t k = 0; k < lengths.size(); ++k) {
      g.paths_[i][i + 1 + k] = g.paths_[i + 1 + k][i] = lengths[k];
    }
  }
}

const RoomInfo* RoomGraph::room(int label) const {
  const int i = index(label);
  return i < 0 ? nullptr : &rooms_[static_cast<std::size_t>(i)];
}

int RoomGraph::index(int label) const {
  const auto it = std::lower_bound(rooms_.begin(), rooms_.end(), label,
                                   [](const RoomInfo& r, int l) { return r.label < l; });
  return it != rooms_.end() && it->label == label ? static_cast<int>(it - rooms_.begin()) : -1;
}

int RoomGraph::roomAt(const Vec2& world) const {
  const Pixel p = grid_.worldToPixel(world);
  return grid_.contains(p) ? labels_.at<int>(p.row, p.col) : 0;
}

std::vector<Pixel> RoomGraph::roomCells(int label) const {
  std::vector<Pixel> cells;
  if (label == 0) return cells;
  for (int r = 0; r < labels_.rows; ++r) {
    for (int c = 0; c < labels_.cols; ++c) {
      if (labels_.at<int>(r, c) == label) cells.push_back(Pixel{c, r});
    }
  }
  return cells;
}

bool RoomGraph::adjacent(int a, int b) const {
  const int lo = std::min(a, b), hi = std::max(a, b);
  return std::any_of(doorways_.begin(), doorways_.end(),
                     [&](const Doorway& d) { return d.room_a == lo && d.room_b == hi; });
}

std::vector<int> RoomGraph::neighbours(int label) const {
  std::vector<int> out;
  for (const auto& d : doorways_) {
    if (d.room_a == label) out.push_back(d.room_b);
    if (d.room_b == label) out.push_back(d.room_a);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

double RoomGraph::pathLength(int a, int b) const {
  const int i = index(a), j = index(b);
  if (i < 0 || j < 0) {
    throw std::out_of_range("no room " + std::to_string(i < 0 ? a : b) + " in the room graph");
  }
  return paths_[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
}

RoomGraph buildRoomGraph(const GridMap& grid, const cv::Mat& labels, RoomSource source,
                         const RoomGraphOptions& options) {
  return RoomGraphBuilder::build(grid, labels, source, options);
}

RoomGraph buildRoomGraph(const World& world, const RoomGraphOptions& options) {
  if (world.grid.countCells(Cell::kFree) == 0) {
    throw InputError(world.source, "image", "the map has no free cell");
  }
  if (!world.rooms.empty() && !options.segment) {
    return buildRoomGraph(world.grid, worldLabels(world), RoomSource::kLabelImage, options);
  }
  // Segment on the working grid, so a coarse floor plan is thresholded finely.
  const GridMap grid = workingGrid(world.grid, options.max_resolution);
  const Segmentation seg = segmentRooms(grid, options.segmentation);
  RoomGraphOptions as_is = options;
  as_is.max_resolution = 0.0;
  return buildRoomGraph(grid, seg.labels, RoomSource::kSegmentation, as_is);
}

GridMap workingGrid(const GridMap& grid, double max_resolution) {
  const int factor = upsampleFactor(grid, max_resolution);
  return factor == 1 ? grid : upsample(grid, factor);
}

int startRoom(const RoomGraph& graph, const Vec2& start) {
  if (const int here = graph.roomAt(start); here != 0) return here;
  // Off every room (in a wall or a doorway's sliver): the room of the nearest labelled cell.
  const GridMap& grid = graph.grid();
  const Pixel p = grid.worldToPixel(start);
  int best = 0;
  long best_d2 = -1;
  for (int r = 0; r < graph.labels().rows; ++r) {
    for (int c = 0; c < graph.labels().cols; ++c) {
      const int label = graph.labels().at<int>(r, c);
      if (label == 0) continue;
      const long d2 =
          static_cast<long>(r - p.row) * (r - p.row) + static_cast<long>(c - p.col) * (c - p.col);
      if (best_d2 < 0 || d2 < best_d2) best_d2 = d2, best = label;
    }
  }
  return best;
}

}  // namespace marblebot::planning
