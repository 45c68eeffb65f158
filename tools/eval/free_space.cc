#include "tools/eval/free_space.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/clearance.h"
#include "common/rng.h"

namespace marblebot::perception::eval {

namespace {
constexpr double kTileMetres = 2.0;  // small next to the 8 m draws near a pose
constexpr int kNearTries = 1000;     // a disc catches about half of its tiles' area
}  // namespace

BandCells::BandCells(const GridMap& grid, const cv::Mat& clearance, ClearanceBand band)
    : grid_(grid), clearance_(clearance), band_(band) {
  tile_ = std::max(1, static_cast<int>(std::lround(kTileMetres / grid.resolution())));
  tiles_x_ = (grid.width() + tile_ - 1) / tile_;
  tiles_y_ = (grid.height() + tile_ - 1) / tile_;
  by_tile_.resize(static_cast<std::size_t>(tiles_x_) * static_cast<std::size_t>(tiles_y_));
  for (int row = 0; row < grid.height(); ++row) {
    for (int col = 0; col < grid.width(); ++col) {
      if (grid.at(Pixel{col, row}) != Cell::kFree) continue;
      const double c = clearance.at<float>(row, col);
      if (c < band.lo || c > band.hi) continue;
      cells_.push_back({col, row});
      by_tile_[static_cast<std::size_t>((row / tile_) * tiles_x_ + col / tile_)].push_back(
          {col, row});
    }
  }
}

Vec2 BandCells::pointIn(std::mt19937_64& rng, Pixel cell) const {
  // Sequenced draws: function arguments are evaluated in an unspecified order.
  const double dx = uniform01(rng) - 0.5;
  const double dy = uniform01(rng) - 0.5;
  return grid_.pixelCentre(cell) + grid_.resolution() * Vec2(dx, dy);
}

// A point drawn in a cell of the band maps back to it, except on the cell's very edge.
bool BandCells::qualifies(const Vec2& p) const {
  if (!grid_.isFree(p)) return false;
  const double c = clearanceAt(clearance_, grid_, p);
  return c >= band_.lo && c <= band_.hi;
}

std::optional<Vec2> BandCells::sample(std::mt19937_64& rng) const {
  if (cells_.empty()) return std::nullopt;
  for (int attempt = 0; attempt < kNearTries; ++attempt) {
    const Pixel c = cells_[uniformIndex(rng, cells_.size())];
    const Vec2 p = pointIn(rng, c);
    if (qualifies(p)) return p;
  }
  return std::nullopt;
}

std::optional<Vec2> BandCells::sampleNear(std::mt19937_64& rng, const Vec2& centre,
                                          double radius) const {
  // The tiles that overlap the disc's bounding box, weighted by their cells: a uniform
  // cell of those, a uniform point in it, kept when inside the disc.
  const Pixel a = grid_.worldToPixel(centre + Vec2(-radius, radius));  // top-left (row down)
  const Pixel b = grid_.worldToPixel(centre + Vec2(radius, -radius));
  const int tx0 = std::clamp(a.col, 0, grid_.width() - 1) / tile_;
  const int tx1 = std::clamp(b.col, 0, grid_.width() - 1) / tile_;
  const int ty0 = std::clamp(a.row, 0, grid_.height() - 1) / tile_;
  const int ty1 = std::clamp(b.row, 0, grid_.height() - 1) / tile_;
  std::vector<const std::vector<Pixel>*> tiles;
  std::vector<std::size_t> upto;  // cumulative cell counts
  std::size_t total = 0;
  for (int ty = ty0; ty <= ty1; ++ty) {
    for (int tx = tx0; tx <= tx1; ++tx) {
      const auto& t = by_tile_[static_cast<std::size_t>(ty * tiles_x_ + tx)];
      if (t.empty()) continue;
      total += t.size();
      tiles.push_back(&t);
      upto.push_back(total);
    }
  }
  if (total == 0) return std::nullopt;
  for (int attempt = 0; attempt < kNearTries; ++attempt) {
    const std::size_t k = uniformIndex(rng, total);
    const std::size_t i =
        static_cast<std::size_t>(std::upper_bound(upto.begin(), upto.end(), k) - upto.begin());
    const std::size_t before = i == 0 ? 0 : upto[i - 1];
    const Vec2 p = pointIn(rng, (*tiles[i])[k - before]);
    if ((p - centre).norm() <= radius && qualifies(p)) return p;
  }
  return std::nullopt;
}

FreeSpace::FreeSpace(const World& world) : world_(world), clearance_(clearanceMetres(world.grid)) {
  for (int row = 0; row < world.grid.height(); ++row)
    for (int col = 0; col < world.grid.width(); ++col)
      if (world.grid.at(Pixel{col, row}) == Cell::kFree)
        levels_.push_back(clearance_.at<float>(row, col));
  std::sort(levels_.begin(), levels_.end());
  levels_.erase(std::unique(levels_.begin(), levels_.end()), levels_.end());
}

double FreeSpace::clearance(const Vec2& p) const { return clearanceAt(clearance_, world_.grid, p); }

const BandCells& FreeSpace::cells(ClearanceBand band) const {
  const auto key = std::make_pair(band.lo, band.hi);
  auto it = bands_.find(key);
  if (it == bands_.end()) it = bands_.emplace(key, BandCells(world_.grid, clearance_, band)).first;
  return it->second;
}

std::optional<Vec2> FreeSpace::sample(std::mt19937_64& rng, double lo, double hi, const Vec2* near,
                                      double near_radius) const {
  const BandCells& band = cells({lo, hi});
  if (band.size() == 0) {
    std::ostringstream why;
    why << world_.source << ": no free cell has a clearance in [" << lo << ", " << hi
        << "] m (the evaluation samples its positions there)";
    throw std::runtime_error(why.str());
  }
  return near ? band.sampleNear(rng, *near, near_radius) : band.sample(rng);
}

ClearanceBand FreeSpace::wallBand(double radius) const {
  ClearanceBand band{radius + 1e-3, radius + 0.02};
  const auto above = std::lower_bound(levels_.begin(), levels_.end(), band.lo);
  if (above != levels_.end()) band.hi = std::max(band.hi, static_cast<double>(*above));
  return band;
}

}  // namespace marblebot::perception::eval
