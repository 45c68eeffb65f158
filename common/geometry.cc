#include "common/geometry.h"

namespace marblebot {

double wrapAngle(double angle) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double wrapped = std::fmod(angle + std::numbers::pi, kTwoPi);
  if (wrapped < 0.0) wrapped += kTwoPi;
  wrapped -= std::numbers::pi;
  // fmod maps +pi to -pi; the convention here is (-pi, pi].
  return wrapped == -std::numbers::pi ? std::numbers::pi : wrapped;
}

Pose2D compose(const Pose2D& a, const Pose2D& b) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, wrapAngle(a.theta + b.theta)};
}

Pose2D inverse(const Pose2D& p) {
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  return {-c * p.x - s * p.y, s * p.x - c * p.y, wrapAngle(-p.theta)};
}

Vec2 toParent(const Pose2D& frame, const Vec2& local) {
  const double c = std::cos(frame.theta), s = std::sin(frame.theta);
  return {frame.x + c * local.x() - s * local.y(), frame.y + s * local.x() + c * local.y()};
}

Vec2 toLocal(const Pose2D& frame, const Vec2& parent) {
  const double c = std::cos(frame.theta), s = std::sin(frame.theta);
  const double dx = parent.x() - frame.x, dy = parent.y() - frame.y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

double angleDiff(double a, double b) { return wrapAngle(b - a); }

}  // namespace marblebot
