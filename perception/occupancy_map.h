// A log-odds occupancy grid built from scans and poses: each beam clears the cells it
// crosses and marks its end cell occupied; a no-return beam clears up to range_max.
// Cells are stored row 0 at the south edge (occupancy_grid_t order); the PNG export flips
// to image order and writes the map_server YAML beside it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/geometry.h"
#include "perception/scan_points.h"

namespace marblebot::perception {

struct OccupancyConfig {
  double resolution = 0.1;    // m per cell
  Vec2 origin{-50.0, -35.0};  // world position of the corner of cell (0, 0), m
  int width = 1000;           // cells
  int height = 700;
  double hit = 0.85;              // log-odds added at a beam's end
  double miss = -0.4;             // log-odds added along a beam
  double clamp = 4.0;             // |log-odds| bound
  double hit_depth = 0.02;        // m: the hit cell is the one this far beyond the surface,
                                  // so a wall on a cell face marks the wall's cell
  double occupied_thresh = 0.65;  // map_server thresholds for the export
  double free_thresh = 0.196;
};

class OccupancyMap {
 public:
  explicit OccupancyMap(OccupancyConfig config = {});

  // Integrates a sweep from the robot at `robot`; beams flagged in `skip` (same size as the
  // ranges, or empty) are left out (e.g. the beams on detected marbles).
  void integrate(const Scan& scan, const Pose2D& robot, const std::vector<bool>& skip = {});

  int width() const { return config_.width; }
  int height() const { return config_.height; }
  const OccupancyConfig& config() const { return config_; }
  double logOdds(int col, int row) const { return cells_[index(col, row)]; }
  bool known(int col, int row) const { return seen_[index(col, row)]; }
  // map_server semantics: -1 unknown, else occupancy in percent; row 0 south.
  std::vector<std::int8_t> toPercent() const;
  // Classification with the export thresholds: 1 occupied, 0 free, -1 unknown.
  int classify(int col, int row) const;
  // Cell containing a world point; false when outside.
  bool cellOf(const Vec2& world, int* col, int* row) const;
  Vec2 cellCentre(int col, int row) const;

  // Writes <stem>.png (map_server trinary: 0 occupied, 254 free, 205 unknown) and
  // <stem>.yaml. Throws std::runtime_error when a file cannot be written.
  void write(const std::string& stem) const;

 private:
  std::size_t index(int col, int row) const {
    return static_cast<std::size_t>(row) * config_.width + col;
  }
  bool inside(int col, int row) const {
    return col >= 0 && row >= 0 && col < config_.width && row < config_.height;
  }
  void update(std::size_t cell, double delta);
  void traceBeam(const Vec2& from, const Vec2& to, bool hit);
  bool clipToMap(Vec2& a, Vec2& b) const;

  OccupancyConfig config_;
  std::vector<float> cells_;
  std::vector<std::uint8_t> seen_;  // bytes, not vector<bool>: the inner loop writes them
};

}  // namespace marblebot::perception
