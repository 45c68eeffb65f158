#include "sim/wall_boxes.h"

namespace marblebot::sim {

std::vector<CellRect> mergeWallCells(const GridMap& grid) {
  const int w = grid.width(), h = grid.height();
  std::vector<char> covered(static_cast<std::size_t>(w) * h, 0);
  auto index = [w](int col, int row) { return static_cast<std::size_t>(row) * w + col; };
  auto open = [&](int col, int row) {
    return grid.at(Pixel{col, row}) == Cell::kOccupied && !covered[index(col, row)];
  };
  std::vector<CellRect> rects;
  for (int row = 0; row < h; ++row) {
    for (int col = 0; col < w; ++col) {
      if (!open(col, row)) continue;
      int cols = 1;
      while (col + cols < w && open(col + cols, row)) ++cols;
      int rows = 1;
      for (; row + rows < h; ++rows) {
        bool full = true;
        for (int c = col; c < col + cols && full; ++c) full = open(c, row + rows);
        if (!full) break;
      }
      for (int r = row; r < row + rows; ++r) {
        for (int c = col; c < col + cols; ++c) covered[index(c, r)] = 1;
      }
      rects.push_back({col, row, cols, rows});
    }
  }
  return rects;
}

WallBox toWallBox(const GridMap& grid, const CellRect& rect) {
  const double res = grid.resolution();
  // Row 0 is the north edge: the rectangle's top row has the largest y.
  const double x0 = grid.origin().x() + rect.col * res;
  const double y_top = grid.origin().y() + (grid.height() - rect.row) * res;
  return {x0 + 0.5 * rect.cols * res, y_top - 0.5 * rect.rows * res, rect.cols * res,
          rect.rows * res};
}

std::vector<WallBox> borderBoxes(const GridMap& grid, double t) {
  const double x0 = grid.origin().x(), y0 = grid.origin().y();
  const double w = grid.widthMetres(), h = grid.heightMetres();
  return {
      {x0 + 0.5 * w, y0 - 0.5 * t, w + 2 * t, t},      // south
      {x0 + 0.5 * w, y0 + h + 0.5 * t, w + 2 * t, t},  // north
      {x0 - 0.5 * t, y0 + 0.5 * h, t, h},              // west
      {x0 + w + 0.5 * t, y0 + 0.5 * h, t, h},          // east
  };
}

}  // namespace marblebot::sim
