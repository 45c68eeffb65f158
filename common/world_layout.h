// A world's floor plan as a short description (worlds/src/<name>.layout.yaml): rooms as
// axis-aligned rectangles, doorways as openings in the wall two rooms share, obstacles as
// filled rectangles. Drawn into the two images a world YAML points at: the map (white
// free, black wall) and the rooms label image (grey level = room label, 0 = none).
//
// Coordinates are metres in the layout frame: origin at the lower-left corner of the
// image, x east, y north. Every coordinate snaps to the nearest pixel.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace marblebot {

// Pixels, half-open [col0, col1) x [row0, row1), rows from the top (image order).
struct PixelRect {
  int col0 = 0;
  int row0 = 0;
  int col1 = 0;
  int row1 = 0;
  int width() const { return col1 - col0; }
  int height() const { return row1 - row0; }
  bool empty() const { return width() <= 0 || height() <= 0; }
  bool contains(const PixelRect& o) const {
    return o.col0 >= col0 && o.row0 >= row0 && o.col1 <= col1 && o.row1 <= row1;
  }
  bool overlaps(const PixelRect& o) const {
    return o.col0 < col1 && col0 < o.col1 && o.row0 < row1 && row0 < o.row1;
  }
};

struct LayoutRoom {
  int label = 0;
  std::string name;
  PixelRect outline;   // the rectangle as written: walls are centred on its edges
  PixelRect interior;  // its free floor, before doorways and obstacles
};

struct LayoutDoorway {
  int room_a = 0;  // the room on the west (vertical wall) or north (horizontal wall) side
  int room_b = 0;
  PixelRect opening;  // the wall pixels removed; each pixel goes to the room on its side
  bool vertical_wall = false;
  int wall_line = 0;  // the shared edge: a column (vertical wall) or a row
};

struct WorldLayout {
  std::string source;  // the layout file
  int width = 0;       // pixels
  int height = 0;
  double resolution = 0.1;  // m/px
  int half_wall = 1;        // pixels of wall on each side of a shared edge
  std::vector<LayoutRoom> rooms;
  std::vector<LayoutDoorway> doorways;
  std::vector<PixelRect> obstacles;
};

// Reads and checks a layout file. Throws InputError naming the file and the field.
WorldLayout parseWorldLayout(const std::string& path);

struct DrawnWorld {
  cv::Mat map;    // CV_8U: 255 free, 0 wall
  cv::Mat rooms;  // CV_8U: room label, 0 on walls and obstacles
};

DrawnWorld drawWorldLayout(const WorldLayout& layout);

}  // namespace marblebot
