#include "planning/roadmap.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <opencv2/ximgproc.hpp>
#include <queue>

#include "common/grid_steps.h"

namespace marblebot::planning {

namespace {

bool on(const cv::Mat& mask, Pixel p) {
  return p.col >= 0 && p.row >= 0 && p.col < mask.cols && p.row < mask.rows &&
         mask.at<std::uint8_t>(p.row, p.col) != 0;
}

}  // namespace

Roadmap::Roadmap(const Brushfire& brushfire, double robot_radius) : brushfire_(brushfire) {
  cv::Mat allowed = brushfire.clearance() >= robot_radius;
  allowed_ = allowed;
  cv::ximgproc::thinning(allowed_, skeleton_, cv::ximgproc::THINNING_ZHANGSUEN);
}

std::vector<Pixel> Roadmap::toSkeleton(Pixel from) const {
  const int w = allowed_.cols;
  std::vector<std::int32_t> parent(static_cast<std::size_t>(w) * allowed_.rows, -2);
  std::deque<Pixel> queue{from};
  parent[static_cast<std::size_t>(from.row) * w + from.col] = -1;
  while (!queue.empty()) {
    const Pixel p = queue.front();
    queue.pop_front();
    if (on(skeleton_, p)) {
      std::vector<Pixel> cells;
      for (std::int32_t at = p.row * w + p.col; at >= 0; at = parent[at]) {
        cells.push_back({at % w, at / w});
      }
      std::reverse(cells.begin(), cells.end());
      return cells;
    }
    for (const GridStep& move : kEightSteps) {
      const Pixel q{p.col + move.dc, p.row + move.dr};
      if (!on(allowed_, q)) continue;
      auto& seen = parent[static_cast<std::size_t>(q.row) * w + q.col];
      if (seen != -2) continue;
      seen = p.row * w + p.col;
      queue.push_back(q);
    }
  }
  return {};
}

std::vector<Pixel> Roadmap::alongSkeleton(Pixel a, Pixel b) const {
  const int w = skeleton_.cols;
  const std::size_t n = static_cast<std::size_t>(w) * skeleton_.rows;
  std::vector<double> g(n, std::numeric_limits<double>::infinity());
  std::vector<std::int32_t> parent(n, -1);
  using Entry = std::pair<double, std::int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const auto h = [&](Pixel p) { return std::hypot(p.col - b.col, p.row - b.row); };
  const std::int32_t start = a.row * w + a.col;
  const std::int32_t target = b.row * w + b.col;
  g[start] = 0.0;
  open.emplace(h(a), start);
  while (!open.empty()) {
    const auto [f, at] = open.top();
    open.pop();
    const Pixel p{at % w, at / w};
    if (f > g[at] + h(p) + 1e-9) continue;
    if (at == target) break;
    for (const GridStep& move : kEightSteps) {
      const Pixel q{p.col + move.dc, p.row + move.dr};
      if (!on(skeleton_, q)) continue;
      const std::int32_t qi = q.row * w + q.col;
      const double cost = g[at] + (move.diagonal ? std::sqrt(2.0) : 1.0);
      if (cost < g[qi]) {
        g[qi] = cost;
        parent[qi] = at;
        open.emplace(cost + h(q), qi);
      }
    }
  }
  if (!std::isfinite(g[target])) return {};
  std::vector<Pixel> cells;
  for (std::int32_t at = target; at >= 0; at = parent[at]) cells.push_back({at % w, at / w});
  std::reverse(cells.begin(), cells.end());
  return cells;
}

std::optional<std::vector<Vec2>> Roadmap::route(Pixel s, Pixel g) const {
  const auto on_ramp = toSkeleton(s);
  auto off_ramp = toSkeleton(g);
  if (on_ramp.empty() || off_ramp.empty()) return std::nullopt;
  const auto middle = alongSkeleton(on_ramp.back(), off_ramp.back());
  if (middle.empty()) return std::nullopt;
  std::reverse(off_ramp.begin(), off_ramp.end());
  std::vector<Pixel> cells = on_ramp;
  cells.insert(cells.end(), middle.begin() + 1, middle.end());
  cells.insert(cells.end(), off_ramp.begin() + 1, off_ramp.end());
  std::vector<Vec2> out;
  for (std::size_t i = 1; i + 1 < cells.size(); ++i) {
    out.push_back(brushfire_.map().pixelCentre(cells[i]));
  }
  return out;
}

}  // namespace marblebot::planning
