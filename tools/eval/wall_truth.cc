#include "tools/eval/wall_truth.h"

#include <algorithm>
#include <cmath>

namespace marblebot::perception::eval {

namespace {

// A directed face in vertex coordinates (column i, row j, rows down): free space on one
// hand, non-free on the other, so the faces around an obstacle chain into one loop.
struct Edge {
  int i0, j0, i1, j1;
  int dx() const { return i1 - i0; }
  int dy() const { return j1 - j0; }
};

double chordDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len = d.norm();
  if (len < 1e-12) return (p - a).norm();
  return std::abs(d.x() * (p.y() - a.y()) - d.y() * (p.x() - a.x())) / len;
}

}  // namespace

double WallTruth::defaultTolerance(double /*resolution*/) { return 0.03; }

WallTruth::WallTruth(const GridMap& grid, double tolerance)
    : width_(grid.width()),
      height_(grid.height()),
      resolution_(grid.resolution()),
      origin_(grid.origin()),
      tolerance_(tolerance > 0.0 ? tolerance : defaultTolerance(grid.resolution())) {
  std::vector<std::vector<int>> loops;
  traceLoops(grid, &loops);
  for (const auto& loop : loops) addPieces(loop);
}

std::int64_t WallTruth::faceKey(int vx, int vy, bool vertical) const {
  return (static_cast<std::int64_t>(vy) * (width_ + 1) + vx) * 2 + (vertical ? 1 : 0);
}

void WallTruth::traceLoops(const GridMap& grid, std::vector<std::vector<int>>* loops) {
  const int w = grid.width(), h = grid.height();
  auto blocked = [&](int col, int row) { return grid.at(Pixel{col, row}) != Cell::kFree; };
  // Every face of a free cell with a non-free neighbour (outside the image is wall), going
  // counter-clockwise (on screen) around the free cell.
  std::vector<Edge> edges;
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      if (blocked(c, r)) continue;
      if (blocked(c, r - 1)) edges.push_back({c + 1, r, c, r});
      if (blocked(c - 1, r)) edges.push_back({c, r, c, r + 1});
      if (blocked(c, r + 1)) edges.push_back({c, r + 1, c + 1, r + 1});
      if (blocked(c + 1, r)) edges.push_back({c + 1, r + 1, c + 1, r});
    }
  }
  auto vertex = [&](int i, int j) { return static_cast<std::size_t>(j) * (w + 1) + i; };
  std::unordered_map<std::size_t, std::vector<int>> out;  // vertex → edges leaving it (≤ 2)
  for (int e = 0; e < static_cast<int>(edges.size()); ++e)
    out[vertex(edges[e].i0, edges[e].j0)].push_back(e);
  auto world = [&](int i, int j) {
    return Vec2(grid.origin().x() + i * grid.resolution(),
                grid.origin().y() + (h - j) * grid.resolution());
  };
  std::vector<bool> used(edges.size(), false);
  for (int start = 0; start < static_cast<int>(edges.size()); ++start) {
    if (used[static_cast<std::size_t>(start)]) continue;
    std::vector<int> loop;
    for (int e = start; e >= 0 && !used[static_cast<std::size_t>(e)];) {
      used[static_cast<std::size_t>(e)] = true;
      const Edge& edge = edges[static_cast<std::size_t>(e)];
      faces_.push_back({world(edge.i0, edge.j0), world(edge.i1, edge.j1)});
      const bool vertical = edge.i0 == edge.i1;
      face_keys_.push_back(
          faceKey(std::min(edge.i0, edge.i1), std::min(edge.j0, edge.j1), vertical));
      loop.push_back(static_cast<int>(faces_.size()) - 1);
      const auto& next = out[vertex(edge.i1, edge.j1)];
      e = -1;
      for (int n : next) {
        if (used[static_cast<std::size_t>(n)]) continue;
        // Two ways on (two non-free cells meeting at a corner): turn towards the free
        // side, so that the two cells stay one obstacle.
        const Edge& cand = edges[static_cast<std::size_t>(n)];
        const bool left = cand.dx() == edge.dy() && cand.dy() == -edge.dx();
        if (next.size() == 1 || left) e = n;
      }
    }
    loops->push_back(std::move(loop));
  }
}

// Split and merge on the faces of one closed loop.
void WallTruth::addPieces(const std::vector<int>& loop) {
  const int n = static_cast<int>(loop.size());
  auto mid = [&](int k) {
    const Face& f = faces_[static_cast<std::size_t>(loop[static_cast<std::size_t>(k % n)])];
    return Vec2(0.5 * (f.a + f.b));
  };
  auto fit = [&](int a, int b, MapWall* wall) {
    LineAccumulator acc;
    for (int k = a; k <= b; ++k) {
      const Face& f = faces_[static_cast<std::size_t>(loop[static_cast<std::size_t>(k % n)])];
      acc.add(f.a);
      acc.add(f.b);
    }
    wall->line = acc.fit();
    wall->faces = b - a + 1;
    wall->max_error = 0.0;
    for (int k = a; k <= b; ++k)
      wall->max_error = std::max(wall->max_error, std::abs(wall->line.distance(mid(k))));
    const Face& first = faces_[static_cast<std::size_t>(loop[static_cast<std::size_t>(a % n)])];
    const Face& last = faces_[static_cast<std::size_t>(loop[static_cast<std::size_t>(b % n)])];
    const Vec2 normal = wall->line.normal();
    wall->line.p0 = first.a - wall->line.distance(first.a) * normal;
    wall->line.p1 = last.b - wall->line.distance(last.b) * normal;
    return wall->max_error <= tolerance_;
  };
  // Open the loop at the face farthest from face 0, then split while a face midpoint
  // strays more than the tolerance from its piece's chord.
  int far = 0;
  for (int k = 1; k < n; ++k)
    if ((mid(k) - mid(0)).norm() > (mid(far) - mid(0)).norm()) far = k;
  std::vector<std::pair<int, int>> pieces;  // [first, last] face positions, last may be ≥ n
  std::vector<std::pair<int, int>> stack{{far, n - 1}, {0, far - 1}};  // far = 0: one empty
  while (!stack.empty()) {
    auto [a, b] = stack.back();
    stack.pop_back();
    if (b < a) continue;
    int worst = a;
    double worst_d = 0.0;
    for (int k = a + 1; k < b; ++k) {
      const double d = chordDistance(mid(k), mid(a), mid(b));
      if (d > worst_d) worst = k, worst_d = d;
    }
    MapWall piece;
    if (b > a && (worst_d > tolerance_ || !fit(a, b, &piece))) {
      // Far from the chord, or (a short piece round a corner, nothing inside the chord)
      // not straight: split at the farthest face, else after the first.
      const int at = worst_d > 0.0 && worst > a ? worst : a + 1;
      stack.push_back({at, b});
      stack.push_back({a, at - 1});
    } else {
      pieces.push_back({a, b});
    }
  }
  std::sort(pieces.begin(), pieces.end());
  // Merge neighbours (the last piece and the first are neighbours too) while their
  // joint fit stays within the tolerance.
  std::vector<std::pair<int, int>> merged;
  for (const auto& p : pieces) {
    MapWall joint;
    if (!merged.empty() && fit(merged.back().first, p.second, &joint))
      merged.back().second = p.second;
    else
      merged.push_back(p);
  }
  MapWall joint;
  if (merged.size() > 1 && fit(merged.back().first, merged.front().second + n, &joint)) {
    merged.front() = {merged.back().first, merged.front().second + n};
    merged.pop_back();
  }
  for (const auto& [a, b] : merged) {
    MapWall wall;
    fit(a, b, &wall);
    const int id = static_cast<int>(walls_.size());
    walls_.push_back(wall);
    for (int k = a; k <= b; ++k)
      wall_of_face_[face_keys_[static_cast<std::size_t>(loop[static_cast<std::size_t>(k % n)])]] =
          id;
  }
}

std::optional<int> WallTruth::wallOfHit(const Vec2& hit, double on_face) const {
  const double res = resolution_;
  const double x = (hit.x() - origin_.x()) / res;
  const double y = height_ - (hit.y() - origin_.y()) / res;  // rows down
  const double kx = std::round(x), ky = std::round(y);
  const bool on_x = std::abs(x - kx) * res <= on_face, on_y = std::abs(y - ky) * res <= on_face;
  if (on_x == on_y) return std::nullopt;  // off every face, or on a vertex
  const std::int64_t key =
      on_x ? faceKey(static_cast<int>(kx), static_cast<int>(std::floor(y)), true)
           : faceKey(static_cast<int>(std::floor(x)), static_cast<int>(ky), false);
  const auto it = wall_of_face_.find(key);
  if (it == wall_of_face_.end()) return std::nullopt;
  return it->second;
}

}  // namespace marblebot::perception::eval
