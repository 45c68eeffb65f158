#include "sim/camera.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "sim/ray_casting.h"

namespace marblebot::sim {

double CameraConfig::fx() const { return 0.5 * width / std::tan(0.5 * hfov); }

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr float kInfF = std::numeric_limits<float>::infinity();

// Colours (RGB). Everything but the marbles is unsaturated, so only marbles are blue.
constexpr std::array<std::uint8_t, 3> kCeiling{236, 232, 222};  // above the wall tops
constexpr double kFloorGrey = 205.0;        // light grey, darkened slightly with distance
constexpr double kWallGreyXFace = 170.0;    // faces normal to x (east / west)
constexpr double kWallGreyYFace = 130.0;    // faces normal to y (north / south)
constexpr double kWallFadeDistance = 20.0;  // m: grey halves at this distance
constexpr double kFloorFadeDistance = 30.0;
constexpr double kAmbient = 0.3;  // marble shading: ambient share of the colour

// The fixed light, pointing towards the light (world frame: from above, south-west).
Eigen::Vector3d lightDirection() { return Eigen::Vector3d(-0.3, -0.5, 1.0).normalized(); }

// The camera in the world plane: its position, forward and left unit vectors, height.
struct CameraFrame {
  Vec2 position;
  Vec2 forward;
  Vec2 left;
  double height;
};

// What one pixel column sees of the walls: rows [top, bottom] are wall at `depth`
// (along the optical axis) in grey `grey`; rows above are ceiling, rows below floor.
struct Column {
  int top;
  int bottom;
  double depth;
  std::uint8_t grey;
};

CameraFrame cameraFrame(const Pose2D& robot, const CameraConfig& config) {
  const Pose2D pose = compose(robot, Pose2D{config.mount_x, 0.0, 0.0});
  const Vec2 forward(std::cos(pose.theta), std::sin(pose.theta));
  return {pose.position(), forward, Vec2(-forward.y(), forward.x()), config.mount_height};
}

std::uint8_t wallGrey(const WallHit& hit) {
  const double base = hit.face == WallFace::kYFace ? kWallGreyYFace : kWallGreyXFace;
  return static_cast<std::uint8_t>(base / (1.0 + hit.distance / kWallFadeDistance) + 0.5);
}

// One 2D traversal per column: walls are vertical extrusions, so the first wall cell
// along the column's horizontal direction decides the whole column.
Column castColumn(const Scene& scene, const CameraFrame& cam, double a,
                  const CameraConfig& config) {
  const int rows = config.height;
  // First row that sees floor when there is no wall: the rows below the horizon.
  const int horizon_floor = static_cast<int>(std::floor(config.cy())) + 1;
  Column column{horizon_floor, horizon_floor - 1, kInf, 0};
  if (scene.walls == nullptr) return column;
  const double stretch = std::sqrt(1.0 + a * a);  // horizontal distance per unit depth
  const Vec2 direction = (cam.forward + a * cam.left) / stretch;
  const WallHit hit = castGridRay(*scene.walls, cam.position, direction, config.clip_far * stretch);
  if (hit.face == WallFace::kNone) return column;
  const double depth = std::max(hit.distance / stretch, 1e-9);
  const double fy = config.fy();
  const double top = config.cy() - fy * (scene.wall_height - cam.height) / depth;
  const double bottom = config.cy() + fy * cam.height / depth;
  column.top = static_cast<int>(std::ceil(std::clamp(top, -1.0, rows + 1.0)));
  column.bottom = static_cast<int>(std::floor(std::clamp(bottom, -1.0, rows + 1.0)));
  column.top = std::clamp(column.top, 0, rows);
  column.bottom = std::clamp(column.bottom, -1, rows - 1);
  column.depth = depth;
  column.grey = wallGrey(hit);
  return column;
}

// Depth along the optical axis of the floor seen by row v (below the horizon only).
double floorDepth(int v, const CameraConfig& config, double camera_height) {
  const double below = v - config.cy();
  return below > 0.0 ? camera_height * config.fy() / below : kInf;
}

// Fills ceiling, walls and floor row by row (row-major writes); with `depth` non-null
// also the depth of each background pixel.
void drawBackground(const std::vector<Column>& columns, const CameraConfig& config,
                    double camera_height, RgbImage* image, std::vector<float>* depth) {
  std::uint8_t* out = image->rgb.data();
  for (int v = 0; v < config.height; ++v) {
    const double floor_depth = floorDepth(v, config, camera_height);
    const auto floor = static_cast<std::uint8_t>(
        std::lround(kFloorGrey * (0.85 + 0.15 / (1.0 + floor_depth / kFloorFadeDistance))));
    for (int u = 0; u < config.width; ++u, out += 3) {
      const Column& c = columns[u];
      float d;
      if (v < c.top) {
        out[0] = kCeiling[0], out[1] = kCeiling[1], out[2] = kCeiling[2];
        d = kInfF;
      } else if (v <= c.bottom) {
        out[0] = out[1] = out[2] = c.grey;
        d = static_cast<float>(c.depth);
      } else {
        out[0] = out[1] = out[2] = floor;
        d = static_cast<float>(floor_depth);
      }
      if (depth != nullptr) (*depth)[static_cast<std::size_t>(v) * config.width + u] = d;
    }
  }
}

// The pixel interval [lo, hi] that the sphere covers along one image axis, from the two
// tangent planes through that axis: `along` is the centre's depth, `across` its offset
// (left or up), `focal` and `centre` the axis' intrinsics. Image coordinates grow
// opposite to `across`. Exact for a sphere, so no pixel of the disc is missed.
bool coverInterval(double along, double across, double radius, double focal, double centre,
                   int size, int* lo, int* hi) {
  const double reach = std::hypot(along, across);
  if (reach <= radius) {  // the camera is within the sphere's slab: cover everything
    *lo = 0, *hi = size - 1;
    return true;
  }
  const double mid = std::atan2(across, along);
  const double half = std::asin(radius / reach);
  const double high_angle = mid + half;  // towards smaller image coordinates
  const double low_angle = mid - half;
  if (high_angle <= -0.5 * std::numbers::pi || low_angle >= 0.5 * std::numbers::pi) {
    return false;  // entirely behind the camera
  }
  const double first =
      high_angle >= 0.5 * std::numbers::pi ? -1.0 : centre - focal * std::tan(high_angle);
  const double last =
      low_angle <= -0.5 * std::numbers::pi ? size + 1.0 : centre - focal * std::tan(low_angle);
  *lo = static_cast<int>(std::floor(std::clamp(first, -1.0, size + 1.0)));
  *hi = static_cast<int>(std::ceil(std::clamp(last, -1.0, size + 1.0)));
  *lo = std::max(*lo, 0);
  *hi = std::min(*hi, size - 1);
  return *lo <= *hi;
}

// The columns [*lo, *hi] where row b's rays can meet the sphere `p`, radius r: the rays
// (1, a, b) meet it where a quadratic in a is non-negative, so each row's span is exact
// and the per-pixel test below only runs on (almost) hit pixels.
void rowSpan(const Eigen::Vector3d& p, double c, double b, const CameraConfig& config, int* lo,
             int* hi) {
  const double k = p.x() + b * p.z();
  const double qa = p.y() * p.y() - c;
  if (qa >= 0.0) return;  // unbounded span (very near sphere): keep the bounding box
  const double qb = k * p.y();
  const double qc = k * k - (1.0 + b * b) * c;
  const double disc = qb * qb - qa * qc;
  if (disc < 0.0) {
    *lo = 1, *hi = 0;  // empty
    return;
  }
  const double sq = std::sqrt(disc);
  const double a_min = (-qb + sq) / qa, a_max = (-qb - sq) / qa;  // qa < 0
  // One pixel of margin each side; the exact per-pixel test decides.
  const double first = std::floor(config.cx() - config.fx() * a_max) - 1.0;
  const double last = std::ceil(config.cx() - config.fx() * a_min) + 1.0;
  *lo = std::max(*lo, static_cast<int>(std::max(first, -1.0)));
  *hi = std::min(*hi, static_cast<int>(std::min(last, config.width + 1.0)));
}

std::uint8_t toByte(double x) { return static_cast<std::uint8_t>(x + 0.5); }  // x in [0, 255]

// A marble that may be in view: its centre in camera coordinates (X forward, Y left,
// Z up) and the exact bounding box of its image.
struct MarbleView {
  const SceneMarble* marble;
  Eigen::Vector3d p;
  double c;  // |p|² − r²
  int u_lo, u_hi, v_lo, v_hi;
};

// Culls a marble by its projection: behind the camera, beyond clip_far, outside the image,
// or behind the walls of every column it spans (when it is too low to show over them).
std::optional<MarbleView> placeMarble(const SceneMarble& marble, const CameraFrame& cam,
                                      const CameraConfig& config, double wall_height,
                                      const std::vector<Column>& columns) {
  const Vec2 rel = marble.position - cam.position;
  const double r = marble.radius;
  MarbleView view{&marble, Eigen::Vector3d(rel.dot(cam.forward), rel.dot(cam.left), r - cam.height),
                  0.0,     0,
                  0,       0,
                  0};
  const Eigen::Vector3d& p = view.p;
  if (p.x() + r <= 0.0 || p.x() - r > config.clip_far) return std::nullopt;
  if (!coverInterval(p.x(), p.y(), r, config.fx(), config.cx(), config.width, &view.u_lo,
                     &view.u_hi) ||
      !coverInterval(p.x(), p.z(), r, config.fy(), config.cy(), config.height, &view.v_lo,
                     &view.v_hi)) {
    return std::nullopt;
  }
  view.c = p.squaredNorm() - r * r;
  if (view.c <= 0.0) return std::nullopt;  // camera inside the marble: nothing sensible
  if (2.0 * r <= wall_height) {
    double farthest_wall = 0.0;
    for (int u = view.u_lo; u <= view.u_hi; ++u) {
      farthest_wall = std::max(farthest_wall, columns[u].depth);
    }
    if (p.x() - r >= farthest_wall) return std::nullopt;
  }
  return view;
}

// Exact ray–sphere intersection for every pixel of the marble's projected outline; a
// pixel takes the marble when the sphere is nearer than the background (walls, floor)
// and than any marble already drawn there (`depth` holds the marbles drawn so far).
void drawMarble(const MarbleView& view, const CameraFrame& cam, const CameraConfig& config,
                const std::vector<Column>& columns, const std::vector<double>& column_a,
                const Eigen::Vector3d& light, RgbImage* image, float* depth, int* ids) {
  const Eigen::Vector3d& p = view.p;
  const double r = view.marble->radius, c = view.c;
  const double fy = config.fy();
  for (int v = view.v_lo; v <= view.v_hi; ++v) {
    const double b = -(v - config.cy()) / fy;
    const double floor_depth = floorDepth(v, config, cam.height);
    int lo = view.u_lo, hi = view.u_hi;
    rowSpan(p, c, b, config, &lo, &hi);
    for (int u = lo; u <= hi; ++u) {
      const double a = column_a[u];
      const Eigen::Vector3d ray(1.0, a, b);  // unit depth along the optical axis
      const double dp = ray.dot(p);
      const double disc = dp * dp - ray.squaredNorm() * c;
      if (disc < 0.0 || dp <= 0.0) continue;
      const double s = c / (dp + std::sqrt(disc));  // nearer root, stable form
      if (s > config.clip_far) continue;
      const Column& col = columns[u];
      const double background = v < col.top ? kInf : v <= col.bottom ? col.depth : floor_depth;
      const std::size_t pixel = static_cast<std::size_t>(v) * config.width + u;
      if (s >= background || s >= depth[pixel]) continue;
      depth[pixel] = static_cast<float>(s);
      if (ids != nullptr) ids[pixel] = view.marble->id;
      const Eigen::Vector3d normal = (s * ray - p) / r;
      const double shade = kAmbient + (1.0 - kAmbient) * std::max(0.0, normal.dot(light));
      std::uint8_t* out = &image->rgb[3 * pixel];
      for (int k = 0; k < 3; ++k) out[k] = toByte(config.marble_colour[k] * shade);
    }
  }
}

}  // namespace

void renderCamera(const Scene& scene, const Pose2D& robot, const CameraConfig& config,
                  RgbImage* image) {
  renderCamera(scene, robot, config, image, nullptr);
}

void renderCamera(const Scene& scene, const Pose2D& robot, const CameraConfig& config,
                  RgbImage* image, CameraTruth* truth) {
  const int width = std::max(config.width, 0);
  const int height = std::max(config.height, 0);
  const std::size_t pixels = static_cast<std::size_t>(width) * height;
  image->width = width;
  image->height = height;
  image->rgb.resize(3 * pixels);
  if (pixels == 0) return;

  if (truth != nullptr) {
    truth->depth.assign(pixels, kInfF);
    truth->marble_id.assign(pixels, -1);
  }
  // A non-finite pose (a physics blow-up) sees a blank frame rather than undefined cells.
  if (!std::isfinite(robot.x) || !std::isfinite(robot.y) || !std::isfinite(robot.theta)) {
    for (std::size_t i = 0; i < pixels; ++i) {
      std::copy(kCeiling.begin(), kCeiling.end(), image->rgb.begin() + 3 * i);
    }
    return;
  }
  const CameraFrame cam = cameraFrame(robot, config);
  std::vector<double> column_a(width);
  std::vector<Column> columns(width);
  for (int u = 0; u < width; ++u) {
    column_a[u] = -(u - config.cx()) / config.fx();
    columns[u] = castColumn(scene, cam, column_a[u], config);
  }

  drawBackground(columns, config, cam.height, image, truth ? &truth->depth : nullptr);

  std::vector<MarbleView> views;
  for (const SceneMarble& marble : scene.marbles) {
    if (auto view = placeMarble(marble, cam, config, scene.wall_height, columns)) {
      views.push_back(*view);
    }
  }
  if (views.empty()) return;
  // The marbles' depth buffer. With truth it is truth->depth (already holding the
  // background); else a per-thread scratch buffer, reset only inside the marbles' boxes
  // (a fresh full-frame buffer per frame costs more than drawing a distant marble).
  float* depth;
  if (truth != nullptr) {
    depth = truth->depth.data();
  } else {
    thread_local std::vector<float> scratch;
    if (scratch.size() < pixels) scratch.resize(pixels);
    depth = scratch.data();
    for (const MarbleView& view : views) {
      for (int v = view.v_lo; v <= view.v_hi; ++v) {
        float* row = depth + static_cast<std::size_t>(v) * width;
        std::fill(row + view.u_lo, row + view.u_hi + 1, kInfF);
      }
    }
  }

  const Eigen::Vector3d world_light = lightDirection();
  const Eigen::Vector3d light(world_light.head<2>().dot(cam.forward),
                              world_light.head<2>().dot(cam.left), world_light.z());
  for (const MarbleView& view : views) {
    drawMarble(view, cam, config, columns, column_a, light, image, depth,
               truth ? truth->marble_id.data() : nullptr);
  }
}

}  // namespace marblebot::sim
