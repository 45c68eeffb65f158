#include "perception/corner_context.h"

#include <algorithm>
#include <cmath>

#include "perception/corner_fit.h"

namespace marblebot::perception {

std::optional<WindowContext> withContext(std::size_t size, std::size_t begin, std::size_t end,
                                         int points) {
  const std::size_t k = static_cast<std::size_t>(std::max(points, 0));
  WindowContext c{begin >= k ? begin - k : 0, std::min(size, end + k)};
  if (c.end - c.begin < end - begin + k) return std::nullopt;
  return c;
}

double chiSquareQuantile(double dof, double z) {
  const double a = 2.0 / (9.0 * dof);
  return dof * std::pow(1.0 - a + z * std::sqrt(a), 3.0);
}

// A convex corner of a block seen far away: the window and its context are explained, within
// the noise, by two straight faces. A marble's flanking beams leave it; a corner's faces go on
// past the window, and with them the two-line model gains points that the circle cannot take.
bool cornerWithFaces(std::span<const Vec2> segment_points, std::size_t begin, std::size_t end,
                     const LidarMarbleConfig& config) {
  if (config.faces_context <= 0) return false;
  const auto c = withContext(segment_points.size(), begin, end, config.faces_context);
  if (!c) return false;
  const std::size_t n = c->end - c->begin;
  const double sse = twoLineSse(segment_points.subspan(c->begin, n));
  // Context on both sides is what a corner gives and a marble rarely does (a marble
  // touches one wall far more often than two): a looser quantile there costs little.
  const bool both_sides = c->begin < begin && c->end > end;
  const double z = both_sides ? config.faces_z_both_sides : config.faces_z;
  return sse / config.noiseVariance() < chiSquareQuantile(static_cast<double>(n) - 4.0, z);
}

// Stronger than the free corner of `cornerWithFaces` (two parameters, not four): with the
// faces' directions known, each point beyond the window must lie on a face's line.
bool alignedCornerWithFaces(std::span<const Vec2> segment_points, std::size_t begin,
                            std::size_t end, const LidarMarbleConfig& config) {
  if (!config.building_axis || config.aligned_faces_context <= 0) return false;
  const auto c = withContext(segment_points.size(), begin, end, config.aligned_faces_context);
  if (!c) return false;
  const std::size_t n = c->end - c->begin;
  const double sse = alignedCornerSse(segment_points.subspan(c->begin, n), *config.building_axis);
  return sse / config.noiseVariance() <
         chiSquareQuantile(static_cast<double>(n) - 2.0, config.aligned_faces_z);
}

}  // namespace marblebot::perception
