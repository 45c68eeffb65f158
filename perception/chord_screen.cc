#include "perception/chord_screen.h"

namespace marblebot::perception {

bool chordFits(const Vec2& a, const Vec2& p, const Vec2& b, const Vec2& sensor, double r_min,
               double r_max, double slack) {
  const Vec2 chord = b - a;
  const double length = chord.norm();
  if (length < 1e-9) return false;
  // Signed distance of P from the chord, positive on the sensor's side.
  const Vec2 normal = Vec2(-chord.y(), chord.x()) / length;
  const double side = normal.dot(sensor - a) >= 0.0 ? 1.0 : -1.0;
  const double h = side * normal.dot(p - a);
  const double product = (p - a).norm() * (p - b).norm();
  return h >= product / (2.0 * r_max) - slack && h <= product / (2.0 * r_min) + slack;
}

}  // namespace marblebot::perception
