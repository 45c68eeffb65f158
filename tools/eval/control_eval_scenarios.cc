#include "tools/eval/control_eval_scenarios.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <queue>
#include <random>

#include "common/rng.h"

namespace marblebot::control {
namespace {

struct Cells {
  const World& world;
  int w() const { return world.grid.width(); }
  int h() const { return world.grid.height(); }
  int index(Pixel p) const { return p.row * w() + p.col; }
  Pixel pixel(int i) const { return {i % w(), i / w()}; }
};

// Breadth-first distances (in cells, 8-connected) from `from` over cells passing `ok`.
template <class Ok>
std::vector<int> bfs(const Cells& cells, Pixel from, Ok ok) {
  std::vector<int> dist(static_cast<std::size_t>(cells.w()) * cells.h(), -1);
  std::vector<int> parent;
  std::queue<int> queue;
  dist[cells.index(from)] = 0;
  queue.push(cells.index(from));
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop();
    const Pixel p = cells.pixel(i);
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const Pixel q{p.col + dc, p.row + dr};
        if ((dr == 0 && dc == 0) || !cells.world.grid.contains(q)) continue;
        const int j = cells.index(q);
        if (dist[j] >= 0 || !ok(q)) continue;
        dist[j] = dist[i] + 1;
        queue.push(j);
      }
    }
  }
  return dist;
}

}  // namespace

std::vector<EvalScenario> roomScenarios(const World& world, const WallDistance& walls, int count,
                                        std::uint64_t seed, const ScenarioConfig& config,
                                        int skip_label) {
  std::vector<EvalScenario> out;
  const Cells cells{world};
  // Free cells per room that could hold the robot at start or goal.
  std::map<int, std::vector<Pixel>> spots;
  for (int r = 0; r < cells.h(); ++r) {
    for (int c = 0; c < cells.w(); ++c) {
      const Pixel p{c, r};
      const int label = world.rooms.empty() ? 1 : world.rooms.labelAt(p);
      if (label == 0 || label == skip_label) continue;
      if (walls.coarse(world.grid.pixelCentre(p)) >= config.start_clearance)
        spots[label].push_back(p);
    }
  }
  std::vector<int> labels;
  for (const auto& [label, list] : spots) labels.push_back(label);
  if (labels.empty()) return out;
  // The project's own draws (common/rng.h): the same scenarios with any standard library.
  std::mt19937_64 rng(seed);
  for (int attempt = 0; static_cast<int>(out.size()) < count && attempt < count * 200; ++attempt) {
    const int label = labels[uniformIndex(rng, labels.size())];
    const auto& list = spots[label];
    const Pixel a = list[uniformIndex(rng, list.size())];
    const Pixel b = list[uniformIndex(rng, list.size())];
    const Vec2 pa = world.grid.pixelCentre(a);
    const Vec2 pb = world.grid.pixelCentre(b);
    const double d = (pb - pa).norm();
    if (d < config.min_distance || d > config.max_distance) continue;
    const auto dist = bfs(cells, a, [&](Pixel q) {
      return (world.rooms.empty() || world.rooms.labelAt(q) == label) &&
             walls.coarse(world.grid.pixelCentre(q)) >= config.path_clearance;
    });
    if (dist[cells.index(b)] < 0) continue;
    EvalScenario s;
    s.kind = "room";
    s.index = static_cast<int>(out.size());
    s.start = {pa.x(), pa.y(), uniform(rng, -std::numbers::pi, std::numbers::pi)};
    s.waypoints = {pb};
    s.line_of_sight = walls.lineClear(pa, pb, config.path_clearance);
    s.room_from = s.room_to = label;
    s.straight = d;
    out.push_back(s);
  }
  return out;
}

std::vector<EvalScenario> doorwayScenarios(const World& world, const WallDistance& walls,
                                           std::uint64_t seed, const ScenarioConfig& config) {
  std::vector<EvalScenario> out;
  if (world.rooms.empty()) return out;
  const Cells cells{world};
  // Boundary cells between two rooms, grouped into doorways by connectivity.
  std::vector<char> boundary(static_cast<std::size_t>(cells.w()) * cells.h(), 0);
  auto otherLabel = [&](Pixel p) {
    const int own = world.rooms.labelAt(p);
    for (const Pixel d : {Pixel{1, 0}, Pixel{-1, 0}, Pixel{0, 1}, Pixel{0, -1}}) {
      const Pixel q{p.col + d.col, p.row + d.row};
      const int other = world.rooms.labelAt(q);
      if (other != 0 && other != own && world.grid.at(q) == Cell::kFree) return other;
    }
    return 0;
  };
  for (int r = 0; r < cells.h(); ++r) {
    for (int c = 0; c < cells.w(); ++c) {
      const Pixel p{c, r};
      if (world.grid.at(p) == Cell::kFree && world.rooms.labelAt(p) != 0 && otherLabel(p) != 0) {
        boundary[cells.index(p)] = 1;
      }
    }
  }
  std::mt19937_64 rng(seed);
  std::vector<char> seen(boundary.size(), 0);
  for (std::size_t i = 0; i < boundary.size(); ++i) {
    if (!boundary[i] || seen[i]) continue;
    // One doorway: boundary cells of the same pair of rooms, 8-connected.
    const Pixel first = cells.pixel(static_cast<int>(i));
    const int la = world.rooms.labelAt(first);
    const int lb = otherLabel(first);
    const auto dist = bfs(cells, first, [&](Pixel q) {
      if (!boundary[cells.index(q)]) return false;
      const int l = world.rooms.labelAt(q);
      return (l == la || l == lb) && (otherLabel(q) == la || otherLabel(q) == lb);
    });
    Vec2 centre = Vec2::Zero();
    Vec2 sum_a = Vec2::Zero();
    int na = 0;
    Vec2 sum_b = Vec2::Zero();
    int nb = 0;
    for (std::size_t j = 0; j < dist.size(); ++j) {
      if (dist[j] < 0) continue;
      seen[j] = 1;
      const Pixel q = cells.pixel(static_cast<int>(j));
      const Vec2 p = world.grid.pixelCentre(q);
      if (world.rooms.labelAt(q) == la) {
        sum_a += p;
        ++na;
      } else {
        sum_b += p;
        ++nb;
      }
    }
    if (na == 0 || nb == 0) continue;
    const Vec2 ca = sum_a / na;
    const Vec2 cb = sum_b / nb;
    centre = 0.5 * (ca + cb);
    const Vec2 normal = (cb - ca).normalized();  // from room a into room b
    for (const double offset : {config.doorway_offset, 0.75 * config.doorway_offset}) {
      const Vec2 pa = centre - offset * normal;
      const Vec2 pb = centre + offset * normal;
      if (walls.coarse(pa) < config.start_clearance || walls.coarse(pb) < config.start_clearance) {
        continue;
      }
      for (int dir = 0; dir < 2; ++dir) {
        EvalScenario s;
        s.kind = "doorway";
        s.index = static_cast<int>(out.size());
        const Vec2 from = dir ? pb : pa;
        const Vec2 to = dir ? pa : pb;
        const Vec2 n = dir ? Vec2(-normal) : normal;
        s.start = {from.x(), from.y(),
                   wrapAngle(std::atan2(n.y(), n.x()) + uniform(rng, -0.5, 0.5))};
        s.waypoints = {to};
        s.line_of_sight = walls.lineClear(from, to, config.path_clearance);
        s.room_from = dir ? lb : la;
        s.room_to = dir ? la : lb;
        s.straight = (to - from).norm();
        out.push_back(s);
      }
      break;
    }
  }
  return out;
}

std::vector<EvalScenario> corridorScenarios(const World& world, const WallDistance& walls,
                                            int label, const ScenarioConfig& config) {
  std::vector<EvalScenario> out;
  const Cells cells{world};
  auto ok = [&](Pixel q) {
    return (world.rooms.empty() || world.rooms.labelAt(q) == label) &&
           walls.coarse(world.grid.pixelCentre(q)) >= config.start_clearance;
  };
  Pixel any{-1, -1};
  for (int i = 0; i < cells.w() * cells.h() && any.col < 0; ++i) {
    if (ok(cells.pixel(i))) any = cells.pixel(i);
  }
  if (any.col < 0) return out;
  // Two sweeps of BFS find (nearly) the two most distant cells; then the path between.
  auto farthest = [&](Pixel from, std::vector<int>* dist_out) {
    const auto dist = bfs(cells, from, ok);
    const auto it = std::max_element(dist.begin(), dist.end());
    if (dist_out) *dist_out = dist;
    return cells.pixel(static_cast<int>(it - dist.begin()));
  };
  const Pixel a = farthest(any, nullptr);
  std::vector<int> dist;
  const Pixel b = farthest(a, &dist);
  // Walk back from b to a along decreasing BFS distance.
  std::vector<Vec2> path{world.grid.pixelCentre(b)};
  Pixel p = b;
  while (dist[cells.index(p)] > 0) {
    Pixel next = p;
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const Pixel q{p.col + dc, p.row + dr};
        if (world.grid.contains(q) && dist[cells.index(q)] >= 0 &&
            dist[cells.index(q)] < dist[cells.index(next)]) {
          next = q;
        }
      }
    }
    p = next;
    path.push_back(world.grid.pixelCentre(p));
  }
  std::reverse(path.begin(), path.end());  // a → b
  for (int dir = 0; dir < 2; ++dir) {
    std::vector<Vec2> route = path;
    if (dir) std::reverse(route.begin(), route.end());
    EvalScenario s;
    s.kind = "corridor";
    s.index = static_cast<int>(out.size());
    const Vec2 towards = route[std::min<std::size_t>(5, route.size() - 1)] - route.front();
    s.start = {route.front().x(), route.front().y(), std::atan2(towards.y(), towards.x())};
    double along = 0.0;
    for (std::size_t i = 1; i < route.size(); ++i) {
      along += (route[i] - route[i - 1]).norm();
      if (along >= config.corridor_spacing || i + 1 == route.size()) {
        s.waypoints.push_back(route[i]);
        along = 0.0;
      }
    }
    s.line_of_sight = walls.lineClear(route.front(), route.back(), config.path_clearance);
    s.room_from = s.room_to = label;
    s.straight = (route.back() - route.front()).norm();
    out.push_back(s);
  }
  return out;
}

}  // namespace marblebot::control
