// Free-space sampling for the evaluations: points of the world grid whose clearance (the
// nearest-cell value of common/clearance.h) lies in a band, drawn from the cells that
// qualify. Clearances are quantised per cell, so on a coarse map a narrow band may hold no
// cell at all: rejection sampling from all of free space would then spend every try and
// find nothing (the 0.7056 m/px reference plan took minutes per run that way). The cells of
// each band are listed once and bucketed in tiles, so a draw near a point costs a few
// tiles, and a band no cell has is a clear error.
#pragma once

#include <map>
#include <opencv2/core.hpp>
#include <optional>
#include <random>
#include <utility>
#include <vector>

#include "common/grid_map.h"
#include "common/world.h"

namespace marblebot::perception::eval {

// A closed interval of clearances, m.
struct ClearanceBand {
  double lo = 0.0;
  double hi = 1e9;
};

// The free cells whose clearance lies in one band, in square tiles of the grid.
class BandCells {
 public:
  BandCells(const GridMap& grid, const cv::Mat& clearance, ClearanceBand band);

  std::size_t size() const { return cells_.size(); }
  // Uniform over the area of the band's cells; nullopt when it has none.
  std::optional<Vec2> sample(std::mt19937_64& rng) const;
  // Uniform over the part of that area within `radius` of `centre`; nullopt when none of
  // it is there (or, being tiny, is not hit in a bounded number of tries).
  std::optional<Vec2> sampleNear(std::mt19937_64& rng, const Vec2& centre, double radius) const;

 private:
  Vec2 pointIn(std::mt19937_64& rng, Pixel cell) const;
  bool qualifies(const Vec2& p) const;

  const GridMap& grid_;
  const cv::Mat& clearance_;
  ClearanceBand band_;
  int tile_ = 1;  // cells per tile side
  int tiles_x_ = 1, tiles_y_ = 1;
  std::vector<Pixel> cells_;                 // all cells of the band
  std::vector<std::vector<Pixel>> by_tile_;  // the same, per tile (row-major tiles)
};

class FreeSpace {
 public:
  explicit FreeSpace(const World& world);
  FreeSpace(const FreeSpace&) = delete;  // its bands refer to its own grid and clearances
  FreeSpace& operator=(const FreeSpace&) = delete;
  double clearance(const Vec2& p) const;
  // A uniform point of free space (or within near_radius of *near) with clearance in
  // [lo, hi]. Throws std::runtime_error when no cell of the world has such a clearance;
  // nullopt when none lies within near_radius of *near.
  std::optional<Vec2> sample(std::mt19937_64& rng, double lo, double hi, const Vec2* near = nullptr,
                             double near_radius = 0.0) const;
  // The clearances of a marble of `radius` resting against a wall: [r + 1 mm, r + 2 cm], or,
  // on a grid too coarse to have such a clearance, up to the lowest clearance above r.
  ClearanceBand wallBand(double radius) const;

 private:
  const BandCells& cells(ClearanceBand band) const;

  const World& world_;
  cv::Mat clearance_;
  std::vector<float> levels_;  // the distinct clearances of free cells, ascending
  mutable std::map<std::pair<double, double>, BandCells> bands_;  // listed on first use
};

}  // namespace marblebot::perception::eval
