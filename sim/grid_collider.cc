#include "sim/grid_collider.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/physics.h"

namespace marblebot::sim {
namespace {

// The class data of a grid geom: a pointer back to its GridCollider.
GridCollider* owner(dGeomID geom) { return *static_cast<GridCollider**>(dGeomGetClassData(geom)); }

extern "C" {
static int collideGrid(dGeomID o1, dGeomID o2, int flags, dContactGeom* contact, int skip) {
  return owner(o1)->collide(o1, o2, flags, contact, skip);
}

static dColliderFn* gridColliderFor(int other_class) {
  // The robot's shapes. (Planes, rays, other grids and trimeshes never meet the grid.)
  switch (other_class) {
    case dBoxClass:
    case dCylinderClass:
    case dSphereClass:
    case dCapsuleClass:
      return &collideGrid;
    default:
      return nullptr;
  }
}

static void gridAabb(dGeomID, dReal aabb[6]) {
  // Everything outside the image is wall, so the grid has no bounds in x and y; the
  // collider itself looks only at the cells under the other geom.
  aabb[0] = -dInfinity;
  aabb[1] = dInfinity;
  aabb[2] = -dInfinity;
  aabb[3] = dInfinity;
  aabb[4] = -dInfinity;
  aabb[5] = dInfinity;
}
}

// Registered once per process, after ODE is initialised (Physics does that first).
int gridClass() {
  static const int number = [] {
    dGeomClass c{};
    c.bytes = sizeof(GridCollider*);
    c.collider = &gridColliderFor;
    c.aabb = &gridAabb;
    c.aabb_test = nullptr;
    c.dtor = nullptr;
    return dCreateGeomClass(&c);
  }();
  return number;
}

dContactGeom& at(dContactGeom* base, int i, int skip) {
  return *reinterpret_cast<dContactGeom*>(reinterpret_cast<char*>(base) + i * skip);
}

double squaredDistance(const dContactGeom& a, const dContactGeom& b) {
  double s = 0;
  for (int k = 0; k < 3; ++k) s += (a.pos[k] - b.pos[k]) * (a.pos[k] - b.pos[k]);
  return s;
}

}  // namespace

void keepSpreadContacts(std::vector<dContactGeom>& found, std::size_t n) {
  if (found.size() <= n) return;
  std::size_t deepest = 0;
  for (std::size_t i = 1; i < found.size(); ++i) {
    if (found[i].depth > found[deepest].depth) deepest = i;
  }
  std::swap(found[0], found[deepest]);
  std::vector<double> nearest(found.size(), std::numeric_limits<double>::infinity());
  for (std::size_t taken = 1; taken < n; ++taken) {
    std::size_t best = taken;
    for (std::size_t i = taken; i < found.size(); ++i) {
      nearest[i] = std::min(nearest[i], squaredDistance(found[i], found[taken - 1]));
      if (nearest[i] > nearest[best]) best = i;
    }
    std::swap(found[taken], found[best]);
    std::swap(nearest[taken], nearest[best]);
  }
  found.resize(n);
}

GridCollider::GridCollider(const GridMap& grid, double wall_height, dSpaceID space)
    : width_(grid.width()),
      height_(grid.height()),
      resolution_(grid.resolution()),
      x0_(grid.origin().x()),
      y_top_(grid.origin().y() + grid.heightMetres()),
      wall_height_(wall_height) {
  ensureOde();
  cells_.resize(grid.cells().size());
  std::transform(grid.cells().begin(), grid.cells().end(), cells_.begin(),
                 [](Cell c) { return c == Cell::kOccupied ? 1 : 0; });
  geom_ = dCreateGeom(gridClass());
  *static_cast<GridCollider**>(dGeomGetClassData(geom_)) = this;
  if (space != nullptr) dSpaceAdd(space, geom_);
  scratch_ = dCreateBox(nullptr, 1, 1, 1);
}

GridCollider::~GridCollider() {
  dGeomDestroy(scratch_);
  dGeomDestroy(geom_);
}

std::vector<CellRect> GridCollider::cellsUnder(double x0, double y0, double x1, double y1) const {
  // Cells whose square meets the rectangle; rows grow southwards.
  const int c0 = static_cast<int>(std::floor((x0 - x0_) / resolution_));
  const int c1 = static_cast<int>(std::floor((x1 - x0_) / resolution_));
  const int r0 = static_cast<int>(std::floor((y_top_ - y1) / resolution_));
  const int r1 = static_cast<int>(std::floor((y_top_ - y0) / resolution_));
  const int w = c1 - c0 + 1, h = r1 - r0 + 1;
  std::vector<CellRect> rects;
  if (w <= 0 || h <= 0) return rects;
  // Greedy rectangles in the window, as mergeWallCells does for the whole map.
  window_.assign(static_cast<std::size_t>(w) * h, 0);
  auto open = [&](int c, int r) {
    std::uint8_t& seen = window_[static_cast<std::size_t>(r) * w + c];
    return !seen && occupied(c0 + c, r0 + r);
  };
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      if (!open(c, r)) continue;
      int cols = 1;
      while (c + cols < w && open(c + cols, r)) ++cols;
      int rows = 1;
      for (; r + rows < h; ++rows) {
        bool full = true;
        for (int k = c; k < c + cols && full; ++k) full = open(k, r + rows);
        if (!full) break;
      }
      for (int rr = r; rr < r + rows; ++rr) {
        for (int k = c; k < c + cols; ++k) window_[static_cast<std::size_t>(rr) * w + k] = 1;
      }
      rects.push_back({c0 + c, r0 + r, cols, rows});
    }
  }
  return rects;
}

int GridCollider::collide(dGeomID grid, dGeomID other, int flags, dContactGeom* contacts,
                          int skip) {
  const int max_contacts = std::max(1, flags & 0xffff);
  dReal box[6];
  dGeomGetAABB(other, box);
  if (box[4] > wall_height_ || box[5] < 0.0) return 0;
  // Two cells of margin: a merged rectangle clipped at the window's edge then reaches
  // past the geom, so its clipped face never looks like the shallowest way out.
  const double margin = 2.0 * resolution_;
  const auto rects = cellsUnder(box[0] - margin, box[2] - margin, box[1] + margin, box[3] + margin);
  if (rects.empty()) return 0;
  found_.clear();
  dContactGeom local[8];
  for (const CellRect& rect : rects) {
    const double sx = rect.cols * resolution_, sy = rect.rows * resolution_;
    dGeomBoxSetLengths(scratch_, sx, sy, wall_height_);
    dGeomSetPosition(scratch_, x0_ + rect.col * resolution_ + 0.5 * sx,
                     y_top_ - rect.row * resolution_ - 0.5 * sy, 0.5 * wall_height_);
    // The scratch box stands where the grid is: contacts as if (grid, other) collided.
    const int n = dCollide(scratch_, other, std::min(8, max_contacts) | (flags & ~0xffff), local,
                           sizeof(dContactGeom));
    for (int i = 0; i < n; ++i) {
      local[i].g1 = grid;
      local[i].g2 = other;
      found_.push_back(local[i]);
    }
  }
  keepSpreadContacts(found_, static_cast<std::size_t>(max_contacts));
  for (std::size_t i = 0; i < found_.size(); ++i)
    at(contacts, static_cast<int>(i), skip) = found_[i];
  return static_cast<int>(found_.size());
}

}  // namespace marblebot::sim
