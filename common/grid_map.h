// A map as a grid of cells in image order (row 0 is the top, north edge), with the
// world <-> pixel transforms of the ROS map_server convention.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "common/geometry.h"

namespace marblebot {

enum class Cell : std::uint8_t { kFree = 0, kOccupied = 1, kUnknown = 2 };

struct Pixel {
  int col = 0;
  int row = 0;
  bool operator==(const Pixel&) const = default;
};

class GridMap {
 public:
  GridMap() = default;
  // origin: world position of the lower-left corner of the image (map_server `origin`).
  GridMap(int width, int height, double resolution, Vec2 origin, std::vector<Cell> cells);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  const Vec2& origin() const { return origin_; }
  double widthMetres() const { return width_ * resolution_; }
  double heightMetres() const { return height_ * resolution_; }

  bool contains(Pixel p) const {
    return p.col >= 0 && p.row >= 0 && p.col < width_ && p.row < height_;
  }
  // Everything outside the image is wall (the reference bigworld is open at its border).
  Cell at(Pixel p) const {
    return contains(p) ? cells_[static_cast<std::size_t>(p.row) * width_ + p.col] : Cell::kOccupied;
  }
  Cell at(const Vec2& world) const { return at(worldToPixel(world)); }
  bool isFree(const Vec2& world) const { return at(world) == Cell::kFree; }
  bool isOccupied(const Vec2& world) const { return at(world) == Cell::kOccupied; }

  // The pixel that contains a world point (may lie outside the image).
  Pixel worldToPixel(const Vec2& world) const;
  // The world position of a pixel's centre.
  Vec2 pixelCentre(Pixel p) const;

  const std::vector<Cell>& cells() const { return cells_; }
  std::size_t countCells(Cell state) const;

 private:
  int width_ = 0;
  int height_ = 0;
  double resolution_ = 1.0;
  Vec2 origin_ = Vec2::Zero();
  std::vector<Cell> cells_;
};

}  // namespace marblebot
