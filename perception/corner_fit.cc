#include "perception/corner_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "perception/line_fit.h"

namespace marblebot::perception {

// SSE of the best two-line model (split at the point farthest from the chord); 0 when the
// window is too short to tell (two lines fit four points exactly).
double twoLineSse(std::span<const Vec2> points) {
  const std::size_t n = points.size();
  if (n < 5) return 0.0;
  const Vec2 a = points.front(), dir = (points.back() - a).normalized();
  std::size_t k = 1;
  double best = -1.0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vec2 d = points[i] - a;
    const double dist = std::abs(dir.x() * d.y() - dir.y() * d.x());
    if (dist > best) best = dist, k = i;
  }
  auto sse = [](std::span<const Vec2> part) {
    if (part.size() < 3) return 0.0;
    const Line line = fitLine(part);
    return line.rms * line.rms * static_cast<double>(part.size());
  };
  // The corner point may belong to either line: take the better split.
  const double with_first = sse(points.subspan(0, k + 1)) + sse(points.subspan(k + 1));
  const double with_second = sse(points.subspan(0, k)) + sse(points.subspan(k));
  return std::min(with_first, with_second);
}

// SSE of the best right-angled corner: two perpendicular lines, the first through
// points[0, k) and the second through points[k, n), over every split with two points or
// more on each face. For one split and the unit vector u (the first face along u, the
// second across it, so u is the second face's normal and Ru the first's), each face's
// best line passes through its points' mean, so
//   SSE(u) = (Ru)ᵀ C₁ (Ru) + uᵀ C₂ u = uᵀ (Rᵀ C₁ R + C₂) u
// with C the faces' scatter matrices and R the quarter turn: the best direction's SSE is
// the smallest eigenvalue of that 2×2 matrix. Three parameters and the split, against the
// free two-line model's four: a far block corner (buildings' corners are right angles) fits
// it within the noise, while a marble's arc, whose tangent turns smoothly, does not.
double rightCornerSse(std::span<const Vec2> points) {
  const std::size_t n = points.size();
  if (n < 4) return 0.0;
  // Sums of x, y, x², xy, y² (about the first point): of the whole window, and of its
  // head points[0, k) as k grows, so that each split's two scatters cost O(1).
  using Sums = Eigen::Matrix<double, 5, 1>;
  const Vec2 origin = points[0];
  auto termsOf = [&](std::size_t i) {
    const Vec2 d = points[i] - origin;
    Sums r;
    r << d.x(), d.y(), d.x() * d.x(), d.x() * d.y(), d.y() * d.y();
    return r;
  };
  Sums total = Sums::Zero();
  for (std::size_t i = 0; i < n; ++i) total += termsOf(i);
  auto scatter = [](const Sums& s, std::size_t count) {
    const double m = static_cast<double>(count);
    Eigen::Matrix2d c;
    c << s(2) - s(0) * s(0) / m, s(3) - s(0) * s(1) / m, s(3) - s(0) * s(1) / m,
        s(4) - s(1) * s(1) / m;
    return c;
  };
  Sums head = termsOf(0) + termsOf(1);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 2; k + 2 <= n; head += termsOf(k), ++k) {
    const Eigen::Matrix2d first = scatter(head, k), second = scatter(total - head, n - k);
    // Rᵀ C R for the quarter turn R swaps the diagonal and negates the off-diagonal.
    const double a = first(1, 1) + second(0, 0), c = first(0, 0) + second(1, 1);
    const double b = -first(0, 1) + second(0, 1);
    const double smallest = 0.5 * (a + c - std::sqrt((a - c) * (a - c) + 4.0 * b * b));
    best = std::min(best, std::max(0.0, smallest));
  }
  return best;
}

// For fixed directions each face's best line passes through its points' mean, and its SSE is
// the scatter of its points across the face. Prefix sums make each split O(1).
double alignedCornerSse(std::span<const Vec2> points, const Vec2& axis) {
  const std::size_t n = points.size();
  if (n == 0) return 0.0;
  const Vec2 across(-axis.y(), axis.x());
  // Sums over points[0, k) of the coordinates along (u) and across (v) the axis, about the
  // first point, and of their squares.
  struct Sums {
    double u = 0.0, uu = 0.0, v = 0.0, vv = 0.0;
  };
  std::vector<Sums> prefix(n + 1);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 d = points[i] - points[0];
    const double u = d.dot(axis), v = d.dot(across);
    const Sums& p = prefix[i];
    prefix[i + 1] = {p.u + u, p.uu + u * u, p.v + v, p.vv + v * v};
  }
  // The SSE of points[from, to) as a face along the axis (its residuals are the v
  // coordinates) or across it (the u coordinates).
  auto face = [&](std::size_t from, std::size_t to, bool along_axis) {
    const double m = static_cast<double>(to - from);
    if (m < 2.0) return 0.0;
    const Sums &a = prefix[from], &b = prefix[to];
    const double sum = along_axis ? b.v - a.v : b.u - a.u;
    const double squares = along_axis ? b.vv - a.vv : b.uu - a.uu;
    return std::max(0.0, squares - sum * sum / m);
  };
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k <= n; ++k) {
    best = std::min(best, face(0, k, true) + face(k, n, false));
    best = std::min(best, face(0, k, false) + face(k, n, true));
  }
  return best;
}

}  // namespace marblebot::perception
