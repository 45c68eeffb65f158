// The rooms of a world as a graph: rooms (area, a free interior point well clear of the
// walls, their cells as a label image), doorways (position, width, the two rooms), the
// adjacency they give, and room-to-room path lengths measured on the map.
//
// Built from a common::World: from its room label image when it has one, otherwise (or
// when asked) from automatic segmentation (planning/segmentation.h).
//
// Path lengths: the shortest path between the two rooms' interior points over the cells
// where the robot fits (clearance ≥ robot_radius), by Dijkstra on the grid with a
// 16-neighbourhood (moves of (1,0), (1,1) and (2,1) cells; a (2,1) move needs both cells it
// crosses free), so a length is at most about 2.7 % above the true any-angle length on
// open floor and never below the straight line. Not through doorways by construction:
// the shortest path may cross a third room. Unreachable pairs are +infinity.
#pragma once

#include <limits>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "common/geometry.h"
#include "common/grid_map.h"
#include "common/world.h"
#include "planning/segmentation.h"

namespace marblebot::planning {

// The robot's bounding disc about its centre: the chassis (0.445 × 0.277 m) reaches
// 0.262 m, the wheels (radius 0.11 m at x = +0.1 m, y = ±0.17 m, 0.05 m wide) 0.287 m.
inline constexpr double kRobotRadius = 0.29;  // m
inline constexpr double kUnreachable = std::numeric_limits<double>::infinity();

struct RoomGraphOptions {
  double robot_radius = kRobotRadius;  // m: path lengths use cells at least this clear
  bool segment = false;                // segment even when the world has a label image
  // Grids coarser than this (m/px) are first upsampled, nearest-neighbour, by the integer
  // factor that brings them to at most this (the reference floor plans are 0.7056 m/px:
  // a doorway is two or three pixels, too coarse to threshold or to fit the robot in).
  double max_resolution = 0.15;
  SegmentationParams segmentation;
};

enum class RoomSource { kLabelImage, kSegmentation };

struct RoomInfo {
  int label = 0;           // the label image's value (1.. for segmentation)
  double area = 0.0;       // free area, m²
  int cells = 0;           // free cells labelled with this room
  Vec2 centroid;           // of its free cells (may lie in a wall for an L-shaped room)
  Vec2 interior;           // the room's cell with the largest clearance (always free)
  double clearance = 0.0;  // m, the clearance at `interior`
};

struct Doorway {
  int room_a = 0;  // room_a < room_b
  int room_b = 0;
  Vec2 position;       // centre of the boundary between the two rooms' cells
  double width = 0.0;  // m, the boundary's length (the longer side of its bounding box)
};

class RoomGraph {
 public:
  RoomGraph() = default;

  RoomSource source() const { return source_; }
  // The grid the rooms were built on (the world's, or its upsampled copy), and the
  // label image on it: CV_32S, room label per cell, 0 on walls and unlabelled cells.
  const GridMap& grid() const { return grid_; }
  const cv::Mat& labels() const { return labels_; }
  double robotRadius() const { return robot_radius_; }

  const std::vector<RoomInfo>& rooms() const { return rooms_; }  // labels ascending
  const std::vector<Doorway>& doorways() const { return doorways_; }
  // nullptr for an unknown label.
  const RoomInfo* room(int label) const;
  // Index of a label in rooms(), -1 if unknown.
  int index(int label) const;
  // 0 outside every room.
  int roomAt(const Vec2& world) const;
  // The free cells of one room on grid() (image order, row-major).
  std::vector<Pixel> roomCells(int label) const;

  // Rooms sharing at least one doorway; neighbours ascending.
  bool adjacent(int a, int b) const;
  std::vector<int> neighbours(int label) const;

  // Shortest free path length between the interior points, m (see the file comment);
  // 0 for a == b, kUnreachable when there is none. Throws std::out_of_range on an
  // unknown label.
  double pathLength(int a, int b) const;
  // The same as a matrix in the order of rooms().
  const std::vector<std::vector<double>>& pathLengths() const { return paths_; }

 private:
  friend struct RoomGraphBuilder;  // room_graph.cc fills the graph in
  RoomSource source_ = RoomSource::kLabelImage;
  GridMap grid_;
  cv::Mat labels_;
  double robot_radius_ = kRobotRadius;
  std::vector<RoomInfo> rooms_;
  std::vector<Doorway> doorways_;
  std::vector<std::vector<double>> paths_;
};

// From the world's room label image, or by segmentation when it has none or
// options.segment is set. Throws InputError (naming world.source) on a world with no
// free cell or with labels that do not match its map's size.
RoomGraph buildRoomGraph(const World& world, const RoomGraphOptions& options = {});

// From a grid and a label image of its size (CV_32S or CV_8U; labels on non-free cells
// are ignored). Upsamples both as options.max_resolution says.
RoomGraph buildRoomGraph(const GridMap& grid, const cv::Mat& labels, RoomSource source,
                         const RoomGraphOptions& options = {});

// The grid rooms are built on: `grid` itself, or its nearest-neighbour upsampling by the
// integer factor that brings it to at most max_resolution (m/px; ≤ 0: never upsample).
GridMap workingGrid(const GridMap& grid, double max_resolution);

// The room that contains the robot's start, or the nearest room to it; 0 if no rooms.
int startRoom(const RoomGraph& graph, const Vec2& start);

}  // namespace marblebot::planning
