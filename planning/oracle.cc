#include "planning/oracle.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <queue>

#include "common/grid_steps.h"

namespace marblebot::planning {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

struct Oracle::Search {
  int source = -1;
  Vec2 source_point;
  std::vector<double> g;
  std::vector<int> parent;
  std::vector<std::uint8_t> closed;
};

Oracle::Oracle(const GridMap& map, const OracleConfig& config)
    : config_(config),
      res_(map.resolution() / config.subdivide),
      w_(map.width() * config.subdivide),
      h_(map.height() * config.subdivide),
      origin_(map.origin()) {
  cv::Mat coarse(map.height(), map.width(), CV_8U);
  for (int r = 0; r < map.height(); ++r) {
    for (int c = 0; c < map.width(); ++c) {
      coarse.at<std::uint8_t>(r, c) = map.at(Pixel{c, r}) == Cell::kFree ? 255 : 0;
    }
  }
  cv::Mat fine;
  cv::resize(coarse, fine, {w_, h_}, 0, 0, cv::INTER_NEAREST);
  // One fine cell of wall around the image: outside the map is wall.
  cv::Mat padded;
  cv::copyMakeBorder(fine, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  cv::Mat dist;
  cv::distanceTransform(padded, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  free_.assign(static_cast<std::size_t>(w_) * h_, 0);
  for (int r = 0; r < h_; ++r) {
    for (int c = 0; c < w_; ++c) {
      // Centre-to-centre distance to the nearest wall cell, less half a cell: to its edge.
      const double clearance = (dist.at<float>(r + 1, c + 1) - 0.5) * res_;
      free_[index(c, r)] = fine.at<std::uint8_t>(r, c) != 0 && clearance >= config.robot_radius;
    }
  }
}

Vec2 Oracle::centre(int i) const {
  const int c = i % w_;
  const int r = i / w_;
  return {origin_.x() + (c + 0.5) * res_, origin_.y() + (h_ - r - 0.5) * res_};
}

bool Oracle::freeAt(const Vec2& p) const {
  const int c = static_cast<int>(std::floor((p.x() - origin_.x()) / res_));
  const int r = static_cast<int>(std::floor(h_ - (p.y() - origin_.y()) / res_));
  return c >= 0 && r >= 0 && c < w_ && r < h_ && free_[index(c, r)];
}

std::optional<int> Oracle::cellOf(const Vec2& p) const {
  const int c = static_cast<int>(std::floor((p.x() - origin_.x()) / res_));
  const int r = static_cast<int>(std::floor(h_ - (p.y() - origin_.y()) / res_));
  const int reach = static_cast<int>(std::ceil(config_.snap_radius / res_));
  std::optional<int> best;
  int best_d2 = reach * reach + 1;
  for (int dr = -reach; dr <= reach; ++dr) {
    for (int dc = -reach; dc <= reach; ++dc) {
      const int cc = c + dc;
      const int rr = r + dr;
      const int d2 = dr * dr + dc * dc;
      if (cc < 0 || rr < 0 || cc >= w_ || rr >= h_ || d2 >= best_d2) continue;
      if (free_[index(cc, rr)]) {
        best = index(cc, rr);
        best_d2 = d2;
      }
    }
  }
  return best;
}

// Amanatides–Woo traversal of the fine grid from a to b: every cell the segment enters
// must be free (where it passes exactly through a corner, both side cells too).
bool Oracle::lineOfSight(const Vec2& a, const Vec2& b) const {
  const double x0 = (a.x() - origin_.x()) / res_;
  const double y0 = h_ - (a.y() - origin_.y()) / res_;  // row axis, downwards
  const double x1 = (b.x() - origin_.x()) / res_;
  const double y1 = h_ - (b.y() - origin_.y()) / res_;
  int c = static_cast<int>(std::floor(x0));
  int r = static_cast<int>(std::floor(y0));
  const int c_end = static_cast<int>(std::floor(x1));
  const int r_end = static_cast<int>(std::floor(y1));
  const auto ok = [&](int cc, int rr) {
    return cc >= 0 && rr >= 0 && cc < w_ && rr < h_ && free_[index(cc, rr)];
  };
  if (!ok(c, r)) return false;
  const double dx = x1 - x0;
  const double dy = y1 - y0;
  const int sc = dx > 0 ? 1 : -1;
  const int sr = dy > 0 ? 1 : -1;
  const double tdx = dx != 0 ? std::abs(1.0 / dx) : kInf;
  const double tdy = dy != 0 ? std::abs(1.0 / dy) : kInf;
  double tx = dx != 0 ? (dx > 0 ? (c + 1 - x0) : (x0 - c)) * tdx : kInf;
  double ty = dy != 0 ? (dy > 0 ? (r + 1 - y0) : (y0 - r)) * tdy : kInf;
  while (c != c_end || r != r_end) {
    if (std::abs(tx - ty) < 1e-12) {
      if (!ok(c + sc, r) || !ok(c, r + sr)) return false;
      c += sc;
      r += sr;
      tx += tdx;
      ty += tdy;
    } else if (tx < ty) {
      c += sc;
      tx += tdx;
    } else {
      r += sr;
      ty += tdy;
    }
    if (tx > 1.0 + 1e-9 && ty > 1.0 + 1e-9 && (c != c_end || r != r_end)) {
      // Numerical guard: past b's parameter without landing on its cell.
      return ok(c, r) && ok(c_end, r_end);
    }
    if (!ok(c, r)) return false;
  }
  return true;
}

Oracle::Search Oracle::run(const Vec2& source, int source_cell, const std::vector<int>& stop_at,
                           const Vec2* heuristic_goal) const {
  const std::size_t n = free_.size();
  Search s;
  s.source = source_cell;
  s.source_point = source;
  s.g.assign(n, kInf);
  s.parent.assign(n, -1);
  s.closed.assign(n, 0);
  const auto pos = [&](int i) { return i == source_cell ? source : centre(i); };
  const auto h = [&](int i) { return heuristic_goal ? (centre(i) - *heuristic_goal).norm() : 0.0; };
  std::vector<std::uint8_t> wanted(n, 0);
  std::size_t pending = 0;
  for (int t : stop_at) {
    if (!wanted[t]) ++pending;
    wanted[t] = 1;
  }
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  s.g[source_cell] = 0.0;
  s.parent[source_cell] = source_cell;
  open.emplace(h(source_cell), source_cell);
  // A diagonal grid step from cell i to (c, r) across the corner of a blocked cell: no line
  // of sight (lineOfSight's rule), so no step of the search.
  const auto cutsACorner = [&](int i, int c, int r) {
    return c != i % w_ && r != i / w_ && (!free_[index(c, i / w_)] || !free_[index(i % w_, r)]);
  };
  while (!open.empty()) {
    const int i = open.top().second;
    open.pop();
    if (s.closed[i]) continue;
    const Vec2 ci = centre(i);
    // Lazy Theta*'s SetVertex: the parent was assumed visible; if not, take the best
    // closed grid neighbour instead. Not a diagonal one across the corner of a blocked cell:
    // that step is no line of sight (lineOfSight), and a path through it would squeeze
    // between two blocked cells (found by OracleProperties).
    if (i != source_cell && !lineOfSight(pos(s.parent[i]), ci)) {
      double best = kInf;
      for (const GridStep& move : kEightSteps) {
        const int c = i % w_ + move.dc;
        const int r = i / w_ + move.dr;
        if (c < 0 || r < 0 || c >= w_ || r >= h_) continue;
        const int j = index(c, r);
        if (!s.closed[j]) continue;
        if (cutsACorner(i, c, r)) continue;
        const double cost = s.g[j] + (centre(j) - ci).norm();
        if (cost < best) {
          best = cost;
          s.parent[i] = j;
        }
      }
      s.g[i] = best;
    }
    s.closed[i] = 1;
    if (wanted[i] && --pending == 0) break;
    const int p = s.parent[i];
    const Vec2 pp = pos(p);
    for (const GridStep& move : kEightSteps) {
      const int c = i % w_ + move.dc;
      const int r = i / w_ + move.dr;
      if (c < 0 || r < 0 || c >= w_ || r >= h_) continue;
      const int j = index(c, r);
      if (!free_[j] || s.closed[j]) continue;
      // The grid step i -> j must itself be a line of sight, so that SetVertex above can
      // always fall back on the cell that reached j.
      if (cutsACorner(i, c, r)) continue;
      const double cost = s.g[p] + (pp - centre(j)).norm();
      if (cost < s.g[j]) {
        s.g[j] = cost;
        s.parent[j] = p;
        open.emplace(cost + h(j), j);
      }
    }
  }
  return s;
}

std::vector<std::optional<double>> Oracle::lengthsFrom(const Vec2& source,
                                                       const std::vector<Vec2>& targets) const {
  std::vector<std::optional<double>> out(targets.size());
  const auto sc = cellOf(source);
  if (!sc) return out;
  std::vector<int> cells;
  std::vector<std::optional<int>> tc;
  for (const Vec2& t : targets) {
    tc.push_back(cellOf(t));
    if (tc.back()) cells.push_back(*tc.back());
  }
  if (cells.empty()) return out;
  const Vec2* goal = targets.size() == 1 ? &targets.front() : nullptr;
  const Search s = run(source, *sc, cells, goal);
  for (std::size_t k = 0; k < targets.size(); ++k) {
    if (!tc[k] || !s.closed[*tc[k]]) continue;
    const int t = *tc[k];
    // A target in sight of the source is reached straight: the search's parents run through
    // cell centres, a few micrometres off the line (OracleProperties).
    if (lineOfSight(source, targets[k])) {
      out[k] = (targets[k] - source).norm();
      continue;
    }
    out[k] = endOnTarget(s, source, t, targets[k]).length;
  }
  return out;
}

Oracle::TargetEnd Oracle::endOnTarget(const Search& s, const Vec2& source, int t,
                                      const Vec2& target) const {
  // End on the exact target: from the cell's parent when it sees the point, else via the
  // cell centre (the target was snapped, or sits in a cell its parent only clips).
  const int p = s.parent[t];
  const Vec2 from = p == s.source ? source : centre(p);
  const double via_parent = lineOfSight(from, target) ? s.g[p] + (from - target).norm() : kInf;
  const double via_centre = s.g[t] + (centre(t) - target).norm();
  return via_parent <= via_centre ? TargetEnd{via_parent, false} : TargetEnd{via_centre, true};
}

std::optional<double> Oracle::length(const Vec2& a, const Vec2& b) const {
  return lengthsFrom(a, {b}).front();
}

std::vector<Vec2> Oracle::path(const Vec2& a, const Vec2& b) const {
  const auto sc = cellOf(a);
  const auto tc = cellOf(b);
  if (!sc || !tc) return {};
  if (lineOfSight(a, b)) return {a, b};  // as lengthsFrom: in sight, straight
  const Search s = run(a, *sc, {*tc}, &b);
  if (!s.closed[*tc]) return {};
  std::vector<Vec2> out{b};
  if (endOnTarget(s, a, *tc, b).via_centre) out.push_back(centre(*tc));
  for (int i = s.parent[*tc]; i != s.source; i = s.parent[i]) out.push_back(centre(i));
  out.push_back(a);
  std::reverse(out.begin(), out.end());
  return out;
}

}  // namespace marblebot::planning
