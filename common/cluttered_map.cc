#include "common/cluttered_map.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "common/grid_steps.h"
#include "common/rng.h"

namespace marblebot {
namespace {

constexpr int kShift = 4;  // OpenCV sub-pixel bits for lines and polygons
constexpr double kSub = 1 << kShift;

cv::Point sub(cv::Point2d p) {
  return {static_cast<int>(std::lround(p.x * kSub)), static_cast<int>(std::lround(p.y * kSub))};
}

// A room's floor between the faces of its walls, in pixels (x right, y down).
struct RoomBox {
  double x0, y0, x1, y1;
  double w() const { return x1 - x0; }
  double h() const { return y1 - y0; }
  cv::Point2d centre() const { return {0.5 * (x0 + x1), 0.5 * (y0 + y1)}; }
};

enum class Kind { kOffice, kMeeting, kStorage, kKitchen, kOpenPlan };

// One drawing pass in pixel coordinates with the generator's random stream.
class Generator {
 public:
  explicit Generator(const ClutteredMapParams& p)
      : p_(p), rng_(streamSeed(p.seed, 10)), wall_px_(0.15 / p.resolution) {
    image_ = cv::Mat(p.height, p.width, CV_8U, cv::Scalar(kSlamUnknown));
    furniture_ = cv::Mat(p.height, p.width, CV_8U, cv::Scalar(0));
    keepout_ = cv::Mat(p.height, p.width, CV_8U, cv::Scalar(0));
  }

  GeneratedMap run();

 private:
  double px(double metres) const { return metres / p_.resolution; }
  double u(double lo, double hi) { return uniform(rng_, lo, hi); }
  int pick(int n) { return static_cast<int>(uniformIndex(rng_, static_cast<std::uint64_t>(n))); }
  bool chance(double probability) { return uniform01(rng_) < probability; }

  void drawShell();
  void drawRooms();
  void splitBand(double y_wall, double y_outer, bool north);
  void wall(cv::Point2d a, cv::Point2d b, double thickness_px, std::uint8_t value = kSlamOccupied);
  void door(cv::Point2d a, cv::Point2d b, double width_px);
  void keepOut(cv::Point2d at, double radius_px);
  void furnish(const RoomBox& room, Kind kind);
  void furnishCorridor();
  void addDiagonalPartition(const RoomBox& room);
  void addCornerCloset(const RoomBox& room);

  // Furniture: a group of shapes drawn into a mask, placed only if it stays on the free
  // floor away from doorways and other furniture and cuts no marble place off.
  using Draw = std::function<void(cv::Mat&)>;
  bool place(const Draw& draw);
  static void box(cv::Mat& m, cv::Point2d c, double w, double h, double angle_deg);
  static void disc(cv::Mat& m, cv::Point2d c, double r);
  static void dot(cv::Mat& m, cv::Point2d c, int size = 1);
  void chair(cv::Mat& m, cv::Point2d c, double angle_deg);
  void tableOnLegs(cv::Mat& m, cv::Point2d c, double w, double h, double angle_deg);

  void roughenEdges();
  void speckle();
  bool reachable() const;
  void clearSpecksThatCutOff();

  ClutteredMapParams p_;
  std::mt19937_64 rng_;
  double wall_px_;
  cv::Mat image_, furniture_, keepout_;
  std::vector<cv::Point> footprint_;
  double corridor_y_ = 0, corridor_half_ = 0, x_west_ = 0, x_east_ = 0;
  double y_north_ = 0, y_south_ = 0;
  std::vector<std::pair<RoomBox, Kind>> rooms_;
  cv::Point2d start_;
  std::vector<cv::Point> specks_;
  int placed_ = 0, rejected_ = 0;
};

void Generator::wall(cv::Point2d a, cv::Point2d b, double thickness_px, std::uint8_t value) {
  // SLAM maps are never quite square to the image: each wall is drawn a fraction of a
  // pixel off its line, which leaves single-pixel steps along it.
  const cv::Point2d d = b - a;
  const double len = std::hypot(d.x, d.y);
  const cv::Point2d normal = len > 0 ? cv::Point2d(-d.y / len, d.x / len) : cv::Point2d(0, 0);
  const double jitter = 0.7 * p_.ragged;
  const cv::Point2d ja = a + normal * u(-jitter, jitter);
  const cv::Point2d jb = b + normal * u(-jitter, jitter);
  cv::line(image_, sub(ja), sub(jb), cv::Scalar(value),
           std::max(1, static_cast<int>(std::lround(thickness_px))), cv::LINE_8, kShift);
}

void Generator::door(cv::Point2d a, cv::Point2d b, double width_px) {
  // Clears the wall between a and b (its length is the doorway) and keeps furniture off.
  cv::line(image_, sub(a), sub(b), cv::Scalar(kSlamFree),
           static_cast<int>(std::lround(wall_px_ + 4)), cv::LINE_8, kShift);
  keepOut(0.5 * (a + b), 0.5 * width_px + px(0.9));
}

void Generator::keepOut(cv::Point2d at, double radius_px) {
  cv::circle(keepout_, sub(at), static_cast<int>(std::lround(radius_px * kSub)), cv::Scalar(255),
             cv::FILLED, cv::LINE_8, kShift);
}

void Generator::drawShell() {
  const double margin = px(1.0);
  x_west_ = margin;
  x_east_ = p_.width - margin;
  y_north_ = margin;
  y_south_ = p_.height - margin;
  // Two chamfered corners: diagonal outer walls.
  const double ne = px(u(5.0, 8.0)), sw = px(u(3.5, 6.0));
  footprint_ = {sub({x_west_, y_north_}),      sub({x_east_ - ne, y_north_}),
                sub({x_east_, y_north_ + ne}), sub({x_east_, y_south_}),
                sub({x_west_ + sw, y_south_}), sub({x_west_, y_south_ - sw})};
  cv::fillPoly(image_, std::vector<std::vector<cv::Point>>{footprint_}, cv::Scalar(kSlamFree),
               cv::LINE_8, kShift);
  corridor_y_ = 0.5 * p_.height + px(u(-2.0, 2.0));
  corridor_half_ = px(1.3);
}

void Generator::splitBand(double y_wall, double y_outer, bool north) {
  // Rooms side by side along the corridor; each may be split into an inner room (door to
  // the corridor) and an outer one (door to the inner room, sometimes to its neighbour).
  const double half = 0.5 * wall_px_;
  double x = x_west_;
  bool open_plan_done = false;
  std::vector<double> xs{x};
  while (x_east_ - x > px(16.0)) {
    x += px(u(6.0, 11.0));
    xs.push_back(x);
  }
  xs.push_back(x_east_);
  const int open_plan = north ? 1 + pick(std::max(1, static_cast<int>(xs.size()) - 3)) : -1;
  const double sign = north ? -1.0 : 1.0;  // from the corridor towards the outer wall
  const double depth = std::abs(y_outer - y_wall);
  std::vector<double> outer_split(xs.size(), 0.0);
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    const double xa = xs[i], xb = xs[i + 1];
    if (i > 0) wall({xa, y_wall}, {xa, y_outer}, wall_px_);
    const bool is_open = static_cast<int>(i) == open_plan && !open_plan_done;
    const bool split = !is_open && chance(0.75);
    const double y_split = y_wall + sign * depth * u(0.4, 0.6);
    // Door to the corridor.
    const double dw = px(u(1.2, 1.8));
    const double dx = u(xa + dw, xb - dw);
    door({dx - 0.5 * dw, y_wall}, {dx + 0.5 * dw, y_wall}, dw);
    auto floor = [&](double ya, double yb) {
      return RoomBox{xa + half, std::min(ya, yb) + half, xb - half, std::max(ya, yb) - half};
    };
    if (is_open) {
      open_plan_done = true;
      rooms_.push_back({floor(y_wall, y_outer), Kind::kOpenPlan});
      continue;
    }
    if (!split) {
      rooms_.push_back({floor(y_wall, y_outer), static_cast<Kind>(pick(4))});
      continue;
    }
    outer_split[i] = y_split;
    wall({xa, y_split}, {xb, y_split}, wall_px_);
    const double iw = px(u(1.0, 1.5));
    const double ix = u(xa + iw + px(0.5), 0.5 * (xa + xb));
    door({ix - 0.5 * iw, y_split}, {ix + 0.5 * iw, y_split}, iw);
    rooms_.push_back({floor(y_wall, y_split), static_cast<Kind>(pick(4))});
    rooms_.push_back({floor(y_split, y_outer), static_cast<Kind>(pick(4))});
  }
  // Doors between neighbouring outer rooms, where both are split (a loop of rooms).
  for (std::size_t i = 1; i + 1 < xs.size(); ++i) {
    if (outer_split[i - 1] == 0.0 || outer_split[i] == 0.0 || !chance(0.5)) continue;
    const double y_in = sign > 0 ? std::max(outer_split[i - 1], outer_split[i])
                                 : std::min(outer_split[i - 1], outer_split[i]);
    const double w = px(u(1.0, 1.4));
    const double y0 = y_in + sign * (w + px(0.6)), y1 = y_outer - sign * (w + px(1.0));
    if ((y1 - y0) * sign <= 0) continue;
    const double yd = u(std::min(y0, y1), std::max(y0, y1));
    door({xs[i], yd - 0.5 * w}, {xs[i], yd + 0.5 * w}, w);
  }
}

void Generator::drawRooms() {
  const double north_wall = corridor_y_ - corridor_half_;
  const double south_wall = corridor_y_ + corridor_half_;
  wall({x_west_, north_wall}, {x_east_, north_wall}, wall_px_);
  wall({x_west_, south_wall}, {x_east_, south_wall}, wall_px_);
  splitBand(north_wall, y_north_, true);
  splitBand(south_wall, y_south_, false);
  // Nothing outside the footprint (interior walls ran to the rectangle's corners), then
  // the outer walls, 0.2 m, centred on the footprint's edges.
  cv::Mat inside(image_.size(), CV_8U, cv::Scalar(0));
  cv::fillPoly(inside, std::vector<std::vector<cv::Point>>{footprint_}, cv::Scalar(255), cv::LINE_8,
               kShift);
  image_.setTo(kSlamUnknown, inside == 0);
  for (std::size_t i = 0; i < footprint_.size(); ++i) {
    const cv::Point2d a(footprint_[i].x / kSub, footprint_[i].y / kSub);
    const auto& n = footprint_[(i + 1) % footprint_.size()];
    wall(a, {n.x / kSub, n.y / kSub}, px(0.2));
  }
  // The corridor's ends stay clear, and so does the start.
  start_ = {x_west_ + px(4.0), corridor_y_};
  keepOut(start_, px(1.6));
}

void Generator::box(cv::Mat& m, cv::Point2d c, double w, double h, double angle_deg) {
  cv::Point2f corners[4];
  cv::RotatedRect(cv::Point2f(c), cv::Size2f(static_cast<float>(w), static_cast<float>(h)),
                  static_cast<float>(angle_deg))
      .points(corners);
  std::vector<cv::Point> poly;
  for (const auto& q : corners) poly.push_back(sub(q));
  cv::fillConvexPoly(m, poly, cv::Scalar(255), cv::LINE_8, kShift);
}

void Generator::disc(cv::Mat& m, cv::Point2d c, double r) {
  cv::circle(m, sub(c), static_cast<int>(std::lround(r * kSub)), cv::Scalar(255), cv::FILLED,
             cv::LINE_8, kShift);
}

void Generator::dot(cv::Mat& m, cv::Point2d c, int size) {
  const cv::Point q(static_cast<int>(std::floor(c.x)), static_cast<int>(std::floor(c.y)));
  cv::rectangle(m, cv::Rect(q.x, q.y, size, size), cv::Scalar(255), cv::FILLED);
}

void Generator::chair(cv::Mat& m, cv::Point2d c, double angle_deg) {
  // What a lidar at 0.4 m sees of a chair: its legs, or the five feet of an office chair.
  const double a = angle_deg * std::numbers::pi / 180.0;
  if (chance(0.5)) {
    const double s = px(0.21);
    for (int leg = 0; leg < 4; ++leg) {
      const double t = a + std::numbers::pi * (0.25 + 0.5 * leg);
      dot(m, c + cv::Point2d(std::cos(t), std::sin(t)) * s * std::numbers::sqrt2);
    }
  } else {
    for (int k = 0; k < 5; ++k) {
      const double t = a + 2.0 * std::numbers::pi * k / 5.0;
      dot(m, c + cv::Point2d(std::cos(t), std::sin(t)) * px(0.3));
    }
  }
}

void Generator::tableOnLegs(cv::Mat& m, cv::Point2d c, double w, double h, double angle_deg) {
  const double a = angle_deg * std::numbers::pi / 180.0;
  const cv::Point2d ex(std::cos(a), std::sin(a)), ey(-std::sin(a), std::cos(a));
  for (int sx : {-1, 1}) {
    for (int sy : {-1, 1}) {
      dot(m, c + ex * (sx * (0.5 * w - px(0.05))) + ey * (sy * (0.5 * h - px(0.05))), 2);
    }
  }
}

bool Generator::reachable() const {
  return marblePlacesReachable(image_, p_.resolution,
                               cv::Point(static_cast<int>(start_.x), static_cast<int>(start_.y)),
                               p_.robot_clearance + 0.05, p_.marble_radius);
}

bool Generator::place(const Draw& draw) {
  cv::Mat mask(image_.size(), CV_8U, cv::Scalar(0));
  draw(mask);
  // Off the floor (outside the building), on a doorway, or on other furniture: refused.
  // Overlapping a wall is fine (furniture pushed against it).
  cv::Mat clash = mask & ((image_ == kSlamUnknown) | keepout_ | furniture_);
  if (cv::countNonZero(clash) > 0) return false;
  cv::Mat before = image_.clone();
  image_.setTo(kSlamOccupied, mask);
  if (!reachable()) {
    before.copyTo(image_);
    ++rejected_;
    return false;
  }
  // A little space between items, so that groups do not fuse into walls of furniture.
  cv::Mat grown;
  cv::dilate(mask, grown, cv::Mat::ones(5, 5, CV_8U));
  furniture_ |= grown;
  ++placed_;
  return true;
}

void Generator::furnish(const RoomBox& room, Kind kind) {
  // Against a wall: a side (0 N, 1 E, 2 S, 3 W), a position along it; depth into the room.
  auto against = [&](double len, double depth, double* angle) {
    const int side = pick(4);
    const double tilt = chance(0.3) ? u(-4.0, 4.0) : 0.0;
    cv::Point2d c;
    if (side == 0 || side == 2) {
      c.x = u(room.x0 + 0.5 * len, room.x1 - 0.5 * len);
      c.y = side == 0 ? room.y0 + 0.5 * depth : room.y1 - 0.5 * depth;
      *angle = tilt;
    } else {
      c.y = u(room.y0 + 0.5 * len, room.y1 - 0.5 * len);
      c.x = side == 3 ? room.x0 + 0.5 * depth : room.x1 - 0.5 * depth;
      *angle = 90.0 + tilt;
    }
    return c;
  };
  auto inside = [&](double margin) {
    return cv::Point2d(u(room.x0 + margin, room.x1 - margin),
                       u(room.y0 + margin, room.y1 - margin));
  };
  auto tries = [&](int want, const std::function<bool()>& attempt) {
    for (int n = 0, got = 0; n < 6 * want && got < want; ++n) got += attempt() ? 1 : 0;
  };
  const double short_side = std::min(room.w(), room.h());
  if (short_side < px(3.0)) return;
  switch (kind) {
    case Kind::kOffice:
      tries(2 + pick(3), [&] {
        double angle = 0;
        const double len = px(u(1.4, 1.8)), depth = px(u(0.7, 0.8));
        const cv::Point2d c = against(len, depth, &angle);
        const double a = angle * std::numbers::pi / 180.0;
        // The chair sits in front of the desk, towards the room's centre.
        cv::Point2d front(-std::sin(a), std::cos(a));
        if ((room.centre() - c).dot(front) < 0) front = -front;
        return place([&, c, angle, front](cv::Mat& m) {
          box(m, c, len, depth, angle);
          chair(m, c + front * (0.5 * depth + px(0.45)), angle + u(-20, 20));
        });
      });
      tries(1 + pick(3), [&] {
        double angle = 0;
        const double s = px(u(0.45, 0.6));
        const cv::Point2d c = against(s, s, &angle);
        return place([&, c, angle](cv::Mat& m) { box(m, c, s, s, angle); });
      });
      break;
    case Kind::kMeeting:
      tries(1, [&] {
        const cv::Point2d c =
            room.centre() + cv::Point2d(u(-px(0.5), px(0.5)), u(-px(0.5), px(0.5)));
        const bool round = chance(0.4);
        const double long_side = std::max(room.w(), room.h()) * p_.resolution;
        const double w =
            round ? px(u(0.5, 0.8)) : px(u(1.8, std::max(1.9, std::min(3.2, long_side - 2.6))));
        const double h = round ? w : px(u(0.9, 1.2));
        const double angle = room.w() > room.h() ? 0.0 : 90.0;
        return place([&, c, w, h, round, angle](cv::Mat& m) {
          if (round) {
            disc(m, c, px(0.25));  // the pedestal of a round table
          } else if (chance(0.5)) {
            tableOnLegs(m, c, w, h, angle);
          } else {
            box(m, c, w, h, angle);
          }
          const int chairs = round ? 4 : 6;
          for (int k = 0; k < chairs; ++k) {
            const double t = 2.0 * std::numbers::pi * (k + 0.5) / chairs;
            const cv::Point2d dir(std::cos(t), std::sin(t));
            const double reach = round ? w + px(0.4) : 0.5 * std::hypot(w, h) + px(0.2);
            chair(m, c + dir * reach, u(0, 90));
          }
        });
      });
      tries(1 + pick(2), [&] {  // sideboards
        double angle = 0;
        const double len = px(u(1.2, 2.0)), depth = px(0.45);
        const cv::Point2d c = against(len, depth, &angle);
        return place([&, c, angle](cv::Mat& m) { box(m, c, len, depth, angle); });
      });
      break;
    case Kind::kStorage:
      tries(3 + pick(4), [&] {
        double angle = 0;
        const double len = px(u(1.5, 3.5)), depth = px(u(0.4, 0.6));
        const cv::Point2d c = against(len, depth, &angle);
        return place([&, c, angle](cv::Mat& m) { box(m, c, len, depth, angle); });
      });
      tries(5 + pick(6), [&] {
        const cv::Point2d c = inside(px(0.8));
        const double w = px(u(0.3, 0.8)), h = px(u(0.3, 0.8)), a = u(0, 90);
        return place([&, c, w, h, a](cv::Mat& m) { box(m, c, w, h, a); });
      });
      break;
    case Kind::kKitchen:
      tries(1, [&] {
        double angle = 0;
        const double len = px(u(2.0, std::min(4.0, short_side * p_.resolution - 0.5)));
        const cv::Point2d c = against(len, px(0.6), &angle);
        return place([&, c, angle](cv::Mat& m) { box(m, c, len, px(0.6), angle); });
      });
      tries(1, [&] {
        const cv::Point2d c = inside(px(1.4));
        return place([&, c](cv::Mat& m) {
          tableOnLegs(m, c, px(0.8), px(0.8), u(0, 90));
          for (int k = 0; k < 4; ++k) {
            const double t = std::numbers::pi * 0.5 * k;
            chair(m, c + cv::Point2d(std::cos(t), std::sin(t)) * px(0.7), u(0, 90));
          }
        });
      });
      tries(1, [&] {
        const cv::Point2d c = inside(px(0.5));
        return place([&, c](cv::Mat& m) { disc(m, c, px(0.18)); });  // a bin
      });
      break;
    case Kind::kOpenPlan:
      addDiagonalPartition(room);
      // Pillars on a grid, then islands of desks back to back with their chairs.
      for (double y = room.y0 + px(4.0); y < room.y1 - px(2.0); y += px(6.0)) {
        for (double x = room.x0 + px(4.0); x < room.x1 - px(2.0); x += px(6.0)) {
          const bool round = chance(0.5);
          const double s = px(u(0.3, 0.45));
          place([&, x, y, round, s](cv::Mat& m) {
            if (round) {
              disc(m, {x, y}, 0.5 * s);
            } else {
              box(m, {x, y}, s, s, 0);
            }
          });
        }
      }
      tries(3 + pick(3), [&] {
        const cv::Point2d c = inside(px(2.0));
        const double a = chance(0.7) ? 0.0 : u(-30, 30);
        const double ar = a * std::numbers::pi / 180.0;
        const cv::Point2d ey(-std::sin(ar), std::cos(ar)), ex(std::cos(ar), std::sin(ar));
        return place([&, c, a, ex, ey](cv::Mat& m) {
          box(m, c, px(3.2), px(1.6), a);
          for (int sx : {-1, 1}) {
            for (int sy : {-1, 1}) chair(m, c + ex * (sx * px(0.8)) + ey * (sy * px(1.3)), a);
          }
        });
      });
      break;
  }
  if (kind != Kind::kOpenPlan && chance(0.3)) addCornerCloset(room);
}

void Generator::addDiagonalPartition(const RoomBox& room) {
  // A free-standing partition at 30..60 degrees: a diagonal wall with floor all round.
  for (int attempt = 0; attempt < 10; ++attempt) {
    const double angle = u(30.0, 60.0) * (chance(0.5) ? 1 : -1) * std::numbers::pi / 180.0;
    const double len = px(u(4.0, 7.0));
    const cv::Point2d c = room.centre() + cv::Point2d(u(-px(2), px(2)), u(-px(2), px(2)));
    const cv::Point2d half = cv::Point2d(std::cos(angle), std::sin(angle)) * (0.5 * len);
    const cv::Point2d a = c - half, b = c + half;
    if (place([&](cv::Mat& m) {
          cv::line(m, sub(a), sub(b), cv::Scalar(255), static_cast<int>(std::lround(wall_px_)),
                   cv::LINE_8, kShift);
        })) {
      return;
    }
  }
}

void Generator::addCornerCloset(const RoomBox& room) {
  // A diagonal wall across one corner of the room with a doorway in its middle.
  const double leg = px(u(2.0, 2.6));
  if (std::min(room.w(), room.h()) < leg + px(2.5)) return;
  const int corner = pick(4);
  const double cx = corner % 2 == 0 ? room.x0 : room.x1;
  const double cy = corner < 2 ? room.y0 : room.y1;
  const double sx = corner % 2 == 0 ? 1 : -1, sy = corner < 2 ? 1 : -1;
  const cv::Point2d a(cx + sx * leg, cy), b(cx, cy + sy * leg);
  const cv::Point2d mid = 0.5 * (a + b), dir = (b - a) * (1.0 / std::hypot(b.x - a.x, b.y - a.y));
  const double dw = px(0.9);
  const std::uint8_t thick = static_cast<std::uint8_t>(std::lround(wall_px_));
  place([&](cv::Mat& m) {
    cv::line(m, sub(a), sub(mid - dir * (0.5 * dw)), cv::Scalar(255), thick, cv::LINE_8, kShift);
    cv::line(m, sub(mid + dir * (0.5 * dw)), sub(b), cv::Scalar(255), thick, cv::LINE_8, kShift);
  });
}

void Generator::furnishCorridor() {
  // Benches and bins along the corridor walls, clear of the start.
  const double y_n = corridor_y_ - corridor_half_ + 0.5 * wall_px_;
  const double y_s = corridor_y_ + corridor_half_ - 0.5 * wall_px_;
  for (int k = 0; k < 8; ++k) {
    const double x = u(x_west_ + px(2.0), x_east_ - px(2.0));
    const bool north = chance(0.5);
    if (chance(0.5)) {
      const double depth = px(0.4);
      const double y = north ? y_n + 0.5 * depth : y_s - 0.5 * depth;
      place([&, x, y, depth](cv::Mat& m) { box(m, {x, y}, px(1.5), depth, 0); });
    } else {
      const double r = px(0.2);
      const double y = north ? y_n + r : y_s - r;
      place([&, x, y, r](cv::Mat& m) { disc(m, {x, y}, r); });
    }
  }
}

void Generator::roughenEdges() {
  if (p_.ragged <= 0) return;
  // Two rounds of bumps (free cells next to a wall become wall) and dents (a wall cell
  // next to free space becomes free where the wall is thick enough to keep no hole),
  // then a fringe of unknown cells: what a scan-matched map's wall edges look like.
  auto pass = [&](double bump, double dent, double fringe) {
    const cv::Mat snap = image_.clone();
    for (int y = 1; y + 1 < snap.rows; ++y) {
      for (int x = 1; x + 1 < snap.cols; ++x) {
        const std::uint8_t v = snap.at<std::uint8_t>(y, x);
        if (v == kSlamFree) {
          bool by_wall = false;
          for (const GridStep& side : kSideSteps)
            by_wall |= snap.at<std::uint8_t>(y + side.dr, x + side.dc) == 0;
          if (!by_wall) continue;
          const double r = uniform01(rng_);
          if (r < bump * p_.ragged) {
            image_.at<std::uint8_t>(y, x) = kSlamOccupied;
          } else if (r < (bump + fringe) * p_.ragged) {
            image_.at<std::uint8_t>(y, x) = kSlamUnknown;
          }
        } else if (v == kSlamOccupied) {
          for (const GridStep& side : kSideSteps) {
            const int fx = x + side.dc, fy = y + side.dr, bx = x - side.dc, by = y - side.dr;
            if (snap.at<std::uint8_t>(fy, fx) != kSlamFree) continue;
            const bool thick = bx > 0 && by > 0 && bx + 1 < snap.cols && by + 1 < snap.rows &&
                               snap.at<std::uint8_t>(by, bx) == kSlamOccupied &&
                               snap.at<std::uint8_t>(by - side.dr, bx - side.dc) == kSlamOccupied;
            if (thick && uniform01(rng_) < dent * p_.ragged)
              image_.at<std::uint8_t>(y, x) = kSlamFree;
            break;
          }
        }
      }
    }
  };
  pass(0.15, 0.10, 0.03);
  pass(0.08, 0.05, 0.02);
}

void Generator::speckle() {
  // Stray returns: single occupied cells in open floor, about one per 8 m².
  const int count = static_cast<int>(p_.width * p_.height * p_.resolution * p_.resolution / 8.0);
  for (int k = 0, tries = 0; k < count && tries < 100 * count; ++tries) {
    const int x = 2 + pick(p_.width - 4), y = 2 + pick(p_.height - 4);
    const cv::Rect around(x - 2, y - 2, 5, 5);
    if (cv::countNonZero(image_(around) != kSlamFree) > 0 || keepout_.at<std::uint8_t>(y, x))
      continue;
    image_.at<std::uint8_t>(y, x) = kSlamOccupied;
    specks_.emplace_back(x, y);
    ++k;
  }
}

void Generator::clearSpecksThatCutOff() {
  // Specks are scattered without a check each (a distance transform per speck is slow);
  // where the finished map has a marble place cut off, the specks around it go.
  const cv::Point start_px(static_cast<int>(start_.x), static_cast<int>(start_.y));
  for (int round = 0; round < 20; ++round) {
    const cv::Mat cut =
        cutOffMarblePlaces(image_, p_.resolution, start_px, p_.robot_clearance, p_.marble_radius);
    if (cv::countNonZero(cut) == 0) return;
    const int grow = static_cast<int>(std::lround(px(1.5)));
    const cv::Rect near =
        cv::boundingRect(cut) + cv::Size(2 * grow, 2 * grow) - cv::Point(grow, grow);
    for (const cv::Point& q : specks_) {
      if (near.contains(q)) image_.at<std::uint8_t>(q) = kSlamFree;
    }
  }
}

GeneratedMap Generator::run() {
  drawShell();
  drawRooms();
  furnishCorridor();
  for (const auto& [room, kind] : rooms_) furnish(room, kind);
  roughenEdges();
  speckle();
  clearSpecksThatCutOff();
  const cv::Point start_px(static_cast<int>(start_.x), static_cast<int>(start_.y));
  GeneratedMap out;
  out.start_px = start_px;
  out.reachable =
      marblePlacesReachable(image_, p_.resolution, start_px, p_.robot_clearance, p_.marble_radius);
  out.image = image_;
  out.resolution = p_.resolution;
  out.origin = Vec2(-0.5 * p_.width * p_.resolution, -0.5 * p_.height * p_.resolution);
  out.robot_start = Pose2D{out.origin.x() + (start_px.x + 0.5) * p_.resolution,
                           out.origin.y() + (p_.height - start_px.y - 0.5) * p_.resolution, 0.0};
  out.rooms = static_cast<int>(rooms_.size()) + 1;  // + the corridor
  out.furniture = placed_;
  out.rejected = rejected_;
  return out;
}

}  // namespace

cv::Mat cutOffMarblePlaces(const cv::Mat& image, double resolution, cv::Point start_px,
                           double robot_clearance, double marble_radius) {
  cv::Mat free_mask(image.rows + 2, image.cols + 2, CV_8U, cv::Scalar(0));
  free_mask(cv::Rect(1, 1, image.cols, image.rows)).setTo(255, image == kSlamFree);
  cv::Mat distance;
  cv::distanceTransform(free_mask, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  // Clearance as common/clearance.h: centre distance less half a cell, in metres.
  const cv::Mat d = distance(cv::Rect(1, 1, image.cols, image.rows));
  const cv::Mat marble = d > static_cast<float>(marble_radius / resolution + 0.5);
  const cv::Mat robot = d >= static_cast<float>(robot_clearance / resolution + 0.5);
  cv::Mat labels;
  cv::connectedComponents(robot, labels, 4, CV_32S);
  int start_label = 0;
  if (cv::Rect(0, 0, image.cols, image.rows).contains(start_px)) {
    start_label = labels.at<int>(start_px);
  }
  if (start_label == 0) return marble;
  return marble & (labels != start_label);
}

bool marblePlacesReachable(const cv::Mat& image, double resolution, cv::Point start_px,
                           double robot_clearance, double marble_radius) {
  return cv::countNonZero(
             cutOffMarblePlaces(image, resolution, start_px, robot_clearance, marble_radius)) == 0;
}

GeneratedMap makeClutteredMap(const ClutteredMapParams& params) {
  if (params.width < 400 || params.height < 400) {
    throw std::invalid_argument("a cluttered map needs at least 400 x 400 px");
  }
  return Generator(params).run();
}

GeneratedMap makeArena(double width, double height, double resolution, double wall) {
  // The walls' outer faces on the image border, so that the image is the arena.
  const int w = static_cast<int>(std::lround((width + 2 * wall) / resolution));
  const int h = static_cast<int>(std::lround((height + 2 * wall) / resolution));
  const int t = static_cast<int>(std::lround(wall / resolution));
  GeneratedMap out;
  out.image = cv::Mat(h, w, CV_8U, cv::Scalar(kSlamOccupied));
  out.image(cv::Rect(t, t, w - 2 * t, h - 2 * t)).setTo(kSlamFree);
  out.resolution = resolution;
  out.origin = Vec2(-0.5 * w * resolution, -0.5 * h * resolution);
  out.robot_start = Pose2D{-0.5 * width + 0.5, 0.0, 0.0};
  out.rooms = 1;
  return out;
}

std::string generatedWorldYaml(const GeneratedMap& map, const std::string& image_file,
                               const std::string& comment, int marble_count) {
  std::ostringstream y;
  y.precision(10);
  y << comment << "image: " << image_file << "\nresolution: " << map.resolution << "\norigin: ["
    << map.origin.x() << ", " << map.origin.y() << ", 0.0]"
    << "\noccupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0"
    << "\n# no rooms image: the planner segments the map into rooms\nwall_height: 2.0"
    << "\nrobot: { start: [" << map.robot_start.x << ", " << map.robot_start.y << ", "
    << map.robot_start.theta << "] }"
    << "\nmarbles:\n  count: " << marble_count
    << "\n  radius: 0.5\n  colour: [0, 0, 204]\n  # no spawn_weights: uniform over the free "
       "area\n";
  return y.str();
}

}  // namespace marblebot
