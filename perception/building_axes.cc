#include "perception/building_axes.h"

#include <cmath>

namespace marblebot::perception {

// Each line votes with its length for its direction α taken four times round (e^{4iα}), so
// that walls along either axis, in either orientation, vote alike; the vote's angle over 4
// is the axis, and its length over the lines' total says how well they agree.
std::optional<Vec2> buildingAxis(std::span<const Line> lines, const BuildingAxesConfig& config) {
  double c = 0.0, s = 0.0, total = 0.0;
  for (const Line& line : lines) {
    const double length = line.length();
    if (!(length >= config.min_length)) continue;
    c += length * std::cos(4.0 * line.alpha);
    s += length * std::sin(4.0 * line.alpha);
    total += length;
  }
  if (total < config.min_support || std::hypot(c, s) < config.min_coherence * total)
    return std::nullopt;
  // α is the normal's angle; the axis along the normal serves as well as the one along the wall.
  const double axis = 0.25 * std::atan2(s, c);
  return Vec2(std::cos(axis), std::sin(axis));
}

}  // namespace marblebot::perception
