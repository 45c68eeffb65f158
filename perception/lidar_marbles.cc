#include "perception/lidar_marbles.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <span>
#include <string>

#include "perception/chord_screen.h"
#include "perception/corner_context.h"
#include "perception/corner_fit.h"
#include "perception/line_fit.h"

namespace marblebot::perception {
namespace {

struct Candidate {
  std::size_t segment = 0;
  std::size_t begin = 0;  // window [begin, end) of the segment
  std::size_t end = 0;
  Circle fixed;  // centre from the fixed-radius fit
  double free_radius = 0.0;
};

double arcSpan(std::span<const Vec2> points, const Vec2& centre) {
  const Vec2 a = points.front() - centre, b = points.back() - centre;
  return std::abs(angleDiff(std::atan2(a.y(), a.x()), std::atan2(b.y(), b.x())));
}

// Running sums over a segment for Kåsa fits of any window in O(1): the normal equations
// of x² + y² + D x + E y + F = 0 need Σx, Σy, Σx², Σxy, Σy², Σxz, Σyz, Σz (z = x² + y²),
// and Σz² gives the fit's algebraic residual. Coordinates are relative to the segment's
// first point, so the sums stay well scaled.
class KasaSums {
 public:
  explicit KasaSums(std::span<const Vec2> points)
      : origin_(points.empty() ? Vec2::Zero() : points[0]) {
    prefix_.assign(points.size() + 1, Row::Zero());
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Vec2 d = points[i] - origin_;
      const double x = d.x(), y = d.y(), z = x * x + y * y;
      Row r;
      r << x, y, x * x, x * y, y * y, x * z, y * z, z, z * z;
      prefix_[i + 1] = prefix_[i] + r;
    }
  }
  // The Kåsa circle of points [begin, end), or nullopt when degenerate; `algebraic_rms`
  // gets the RMS of x² + y² + D x + E y + F over the points.
  std::optional<Circle> fit(std::size_t begin, std::size_t end, double* algebraic_rms) const {
    const Row s = prefix_[end] - prefix_[begin];
    const double n = static_cast<double>(end - begin);
    Eigen::Matrix3d a;
    a << s(2), s(3), s(0), s(3), s(4), s(1), s(0), s(1), n;
    const Eigen::Vector3d b(-s(5), -s(6), -s(7));
    Eigen::Vector3d solution;
    auto circle = solveKasaNormalEquations(a, b, origin_, &solution);
    // Least squares: min Σ(z + D x + E y + F)² = Σz² − solutionᵀ b.
    *algebraic_rms = std::sqrt(std::max(0.0, s(8) - solution.dot(b)) / n);
    return circle;
  }

 private:
  using Row = Eigen::Matrix<double, 9, 1>;
  Vec2 origin_;
  std::vector<Row> prefix_;
};

// A lower bound on the RMS of any circle of radius `radius` through the points, from the
// Kåsa fit's algebraic RMS `a` (exact, no approximation): Kåsa minimises the algebraic
// residual (d − r)(d + r) over all circles, so for the circle of radius r that fits best
// geometrically, with residuals e_i = d_i − r, RMS e and |e_i| ≤ √n · RMS e,
//   a² ≤ mean(e_i² (2r + e_i)²) ≤ RMS e² (2r + √n RMS e)².
// So RMS e ≥ the root of x (2r + √n x) = a. A window whose bound exceeds the allowed RMS
// fails the RMS test of the fixed-radius fit, and is dropped before any refinement.
double circleRmsLowerBound(double a, double radius, std::size_t n) {
  const double k = std::sqrt(static_cast<double>(n));
  return (-2.0 * radius + std::sqrt(4.0 * radius * radius + 4.0 * k * a)) / (2.0 * k);
}

// Fits one window and applies every acceptance test; nullopt when it is no marble arc.
// `kasa` is the window's algebraic fit when the caller has it already.
std::optional<Candidate> tryWindow(std::span<const Vec2> points, const Vec2& sensor,
                                   const LidarMarbleConfig& config, std::string* why = nullptr,
                                   std::optional<Circle> kasa_given = std::nullopt,
                                   bool at_sweep_edge = false) {
  auto reject = [&](const char* reason) -> std::optional<Candidate> {
    if (why) *why = reason;
    return std::nullopt;
  };
  const double section = config.sectionRadius();
  const auto kasa = kasa_given ? kasa_given : fitCircleKasa(points);
  if (!kasa) return reject("no Kasa fit");
  if (std::abs(kasa->radius - section) > config.kasa_tolerance * section) {
    return reject("Kasa radius far off");
  }
  // Cheap tests on the algebraic circle first: it must bulge towards the sensor.
  {
    double near = std::numeric_limits<double>::infinity();
    for (const Vec2& p : points) near = std::min(near, (p - sensor).norm());
    if ((kasa->centre - sensor).norm() - near < 0.25 * section) return reject("curves away");
  }
  const Circle free = refineCircle(points, *kasa);
  const Circle fixed = refineCircle(points, free, section);
  if (fixed.rms > config.allowedRms()) return reject("rms");
  // Curvature towards the sensor: the centre lies beyond the nearest arc point.
  double nearest = std::numeric_limits<double>::infinity();
  for (const Vec2& p : points) nearest = std::min(nearest, (p - sensor).norm());
  if ((fixed.centre - sensor).norm() - nearest < 0.5 * section) return reject("curves away");
  if (arcSpan(points, fixed.centre) < config.min_span) return reject("span");
  // The model tests compare residual sums of squares in units of the noise (σ²): a
  // likelihood-ratio test of nested models with known σ, so that a short noisy arc (five
  // points at 8 m) is judged by what its points can tell, not by fixed ratios that only
  // many points meet.
  const double n = static_cast<double>(points.size());
  const double s2 = config.noiseVariance();
  auto sse = [n](double rms) { return rms * rms * n; };
  // The radius: the free fit must not explain the points significantly better than the
  // section radius does (and never be far off).
  if (std::abs(free.radius - section) > config.radius_tolerance * section &&
      (std::abs(free.radius - section) > config.max_radius_tolerance * section ||
       (sse(fixed.rms) - sse(free.rms)) / s2 > config.radius_chi2))
    return reject("radius");
  // A circle must explain the points significantly better than one straight line (same
  // number of parameters) ...
  const Line line = fitLine(points);
  if ((sse(line.rms) - sse(fixed.rms)) / s2 < config.line_chi2) {
    if (why)
      *why = "line fits nearly as well (line rms " + std::to_string(line.rms) + ", circle " +
             std::to_string(fixed.rms) + ")";
    return std::nullopt;
  }
  // ... and two lines meeting at a corner (two more parameters and the split) must not
  // explain them significantly better than the circle.
  if ((sse(fixed.rms) - twoLineSse(points)) / s2 > config.corner_chi2)
    return reject("corner fits better");
  // ... nor a right-angled corner (three parameters and the split, one more than the
  // circle's): `right_corner_chi2` is how much worse than the circle it may fit and still
  // make the window a corner.
  if ((rightCornerSse(points) - sse(fixed.rms)) / s2 < config.right_corner_chi2)
    return reject("right-angled corner fits as well");
  // ... nor a right-angled corner with its faces along the building's axes (as many
  // parameters as the circle), by a bound that is stricter for a short window and at the
  // sweep's edge (LidarMarbleConfig::alignedCornerBound).
  if (config.building_axis) {
    const double worse = (alignedCornerSse(points, *config.building_axis) - sse(fixed.rms)) / s2;
    if (worse < config.alignedCornerBound(points.size(), at_sweep_edge))
      return reject("corner along the building's axes fits as well");
  }
  Candidate c;
  c.fixed = fixed;
  c.free_radius = free.radius;
  return c;
}

// A marble stops every beam that crosses it. A beam outside the window whose ray passes
// well inside the fitted circle but returns from behind it, or does not return at all
// (`open_angles`: the beams with no return), saw through the "marble": a wall corner
// fitted by a circle does this (its walls recede faster than a circle's flanks), so do
// flat walls bent by noise and the end of a wall seen against open space. Grazing rays
// (within `margin` of the edge) are not judged: the fitted centre is only known to a few
// centimetres. Returns in front of the circle are not judged either: in a grid world a
// marble is often hidden in part by the end of a wall it touches, with no range jump.
bool seenThrough(const std::vector<Segment>& segments, std::size_t segment, std::size_t begin,
                 std::size_t end, const Vec2& centre, const Vec2& sensor,
                 std::span<const double> open_angles, const LidarMarbleConfig& config) {
  const double section = config.sectionRadius();
  const double margin = 0.5 * config.look_through_base + config.noise_sigma;
  const double tolerance = config.look_through_base + 3.0 * config.noise_sigma;
  const Vec2 oc = centre - sensor;
  // The depth at which a ray at `angle` enters the circle, or nullopt for a grazing ray.
  auto entry = [&](const Vec2& ray) -> std::optional<double> {
    const double along = oc.dot(ray);
    const double perp2 = oc.squaredNorm() - along * along;
    if (along <= 0.0 || perp2 > (section - margin) * (section - margin)) return std::nullopt;
    return along - std::sqrt(section * section - perp2);
  };
  for (double angle : open_angles)
    if (entry(Vec2(std::cos(angle), std::sin(angle)))) return true;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    for (std::size_t i = 0; i < segments[s].size(); ++i) {
      if (s == segment && i >= begin && i < end) continue;
      const ScanPoint& p = segments[s][i];
      if (!(p.range > 0.0)) continue;
      // The beam's direction from its point (no trigonometry: this loop runs per candidate).
      const auto depth = entry((p.robot - sensor) / p.range);
      if (depth && p.range > *depth + tolerance) return true;
    }
  }
  return false;
}

// Whether a wall face's line, fitted to `points`, is straight within the noise and passes
// within `cut` of the circle's centre (or has the centre on its far side from the sensor):
// then the circle contains part of the wall, and no marble can be there. Returns that line.
std::optional<Line> cuttingFace(std::span<const Vec2> points, const Circle& circle,
                                const Vec2& sensor, double cut, double sigma) {
  const Line line = fitLine(points);
  if (line.rms > 0.005 + 1.5 * sigma) return std::nullopt;  // not straight: no wall
  // Signed distance of the centre from the line, positive on the sensor's side.
  const double sensor_side = line.distance(sensor) >= 0.0 ? 1.0 : -1.0;
  if (sensor_side * line.distance(circle.centre) >= cut) return std::nullopt;
  return line;
}

// The far view of a face running into the window: only one or two points lie beyond the
// window's end, too few for a line of their own, so the window's `short_face_points` end
// points join them. If all of them lie on one line within the noise and that line cuts the
// circle (as `wallRunsInto` judges it), the window is the end of a face, a block's corner
// seen from 7-10 m. A marble's arc bends too sharply at its silhouette for its end points
// and a wall point beside it to be straight, unless the noise hides the bend.
bool shortFaceCuts(std::span<const ScanPoint> segment, std::size_t begin, std::size_t end, int side,
                   const std::vector<Vec2>& beyond, const Circle& circle, const Vec2& sensor,
                   double cut, const LidarMarbleConfig& config) {
  if (config.short_face_points <= 0 || beyond.empty()) return false;
  std::vector<Vec2> face = beyond;
  const long step = side == 0 ? -1 : 1;
  for (long k = side == 0 ? long(begin) : long(end) - 1;
       k >= long(begin) && k < long(end) && face.size() < beyond.size() + config.short_face_points;
       k -= step)
    face.push_back(segment[std::size_t(k)].robot);
  return face.size() >= 3 && cuttingFace(face, circle, sensor, cut, config.noise_sigma);
}

// A wall face that runs on into the window: beyond one end of the window, in the same
// segment, the points leave the circle and lie on a straight line; if that line, extended,
// passes through the circle (or has the centre on its far side) and the window's own points
// next to that end lie on it too, the "arc" is the face plus whatever follows it (a wall
// end's corner, a jamb, a marble behind): a marble cannot contain a wall. Measured on the
// tuning seeds, most corner detections are this. A real marble beside a wall passes: the
// wall is tangent to it (the sphere touches the wall at 0.5 m from its centre, the scan
// plane's section is 0.49 m) and only the arc point at the contact, if any, lies on the
// wall's line. What it costs: a marble resting just beyond a wall end whose face's line is
// tangent to its near side has its centre behind that line too, and at σ = 0.03 the arc's
// points near the tangent lie within the line's noise band (13 of 2268 marbles on the
// tuning seeds; none at σ = 0.01).
bool wallRunsInto(std::span<const ScanPoint> segment, std::size_t begin, std::size_t end,
                  const Circle& circle, const Vec2& sensor, const LidarMarbleConfig& config) {
  const double section = config.sectionRadius();
  const double sigma = config.noise_sigma;
  const double on_circle = 0.01 + 2.0 * sigma;  // still the arc: skip
  const double on_line = 0.005 + 2.5 * sigma;   // a window point on the wall's line
  const double cut = section - (config.wall_cut_margin + 3.0 * sigma);
  std::vector<Vec2> beyond;
  for (int side = 0; side < 2; ++side) {
    // Walk outwards from the window's end on this side.
    const long step = side == 0 ? -1 : 1;
    long i = side == 0 ? long(begin) - 1 : long(end);
    auto inside = [&](long k) { return k >= 0 && k < long(segment.size()); };
    while (inside(i) &&
           std::abs((segment[std::size_t(i)].robot - circle.centre).norm() - section) <= on_circle)
      i += step;
    beyond.clear();
    for (; inside(i) && beyond.size() < 6; i += step)
      beyond.push_back(segment[std::size_t(i)].robot);
    if (beyond.size() < 3) {
      if (shortFaceCuts(segment, begin, end, side, beyond, circle, sensor, cut, config))
        return true;
      continue;
    }
    const auto face = cuttingFace(beyond, circle, sensor, cut, sigma);
    if (!face) continue;
    const Line& line = *face;
    // The window's points at this end that lie on the line, counted inwards.
    int on = 0;
    for (long k = side == 0 ? long(begin) : long(end) - 1; k >= long(begin) && k < long(end);
         k -= step) {
      if (std::abs(line.distance(segment[std::size_t(k)].robot)) > on_line) break;
      ++on;
    }
    if (on >= config.wall_run_points) return true;
  }
  return false;
}

}  // namespace

std::string explainArc(std::span<const Vec2> points, const Vec2& sensor,
                       const LidarMarbleConfig& config) {
  std::string why = "accepted";
  if (points.size() < static_cast<std::size_t>(std::max(3, config.min_points)))
    return "too few points";
  tryWindow(points, sensor, config, &why);
  return why;
}

std::vector<LidarMarble> detectLidarMarbles(const std::vector<Segment>& segments,
                                            const Vec2& sensor_in_robot, const Pose2D& robot,
                                            const LidarMarbleConfig& config,
                                            std::span<const double> open_angles) {
  const double section = config.sectionRadius();
  const double max_chord = 2.0 * section * 1.15;
  const std::size_t min_points = static_cast<std::size_t>(std::max(3, config.min_points));
  std::vector<Candidate> candidates;
  std::vector<Vec2> points;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    points.clear();
    for (const ScanPoint& p : segments[s]) points.push_back(p.robot);
    const std::size_t n = points.size();
    const KasaSums sums(points);
    const double kasa_tolerance = config.kasa_tolerance * section;
    const double r_min = section - kasa_tolerance, r_max = section + kasa_tolerance;
    const double chord_slack = 0.01 + 5.0 * config.noise_sigma;
    for (std::size_t i = 0; i + min_points <= n; ++i) {
      if ((points[i] - sensor_in_robot).norm() > config.max_range) continue;
      std::size_t end = i + 1;
      while (end < n && (points[end] - points[i]).norm() <= max_chord) ++end;
      // The longest window from i that is a marble arc.
      for (std::size_t e = end; e >= i + min_points; --e) {
        // O(1) screens first (chord, then the algebraic fit and its residual bound): they
        // drop almost every window before any refinement.
        if (!chordFits(points[i], points[(i + e - 1) / 2], points[e - 1], sensor_in_robot, r_min,
                       r_max, chord_slack))
          continue;
        double algebraic_rms = 0.0;
        const auto kasa = sums.fit(i, e, &algebraic_rms);
        if (!kasa || std::abs(kasa->radius - section) > kasa_tolerance) continue;
        if (circleRmsLowerBound(algebraic_rms, section, e - i) > config.allowedRms()) continue;
        const auto window = std::span<const Vec2>(points).subspan(i, e - i);
        const bool at_edge =
            config.sweep_beams > 0 &&
            (segments[s][i].beam == 0 || segments[s][e - 1].beam == config.sweep_beams - 1);
        auto c = tryWindow(window, sensor_in_robot, config, nullptr, kasa, at_edge);
        if (c &&
            (cornerWithFaces(points, i, e, config) || alignedCornerWithFaces(points, i, e, config)))
          c.reset();
        if (c && !wallRunsInto(segments[s], i, e, c->fixed, sensor_in_robot, config) &&
            !seenThrough(segments, s, i, e, c->fixed.centre, sensor_in_robot, open_angles,
                         config)) {
          c->segment = s;
          c->begin = i;
          c->end = e;
          candidates.push_back(*c);
          // Starts inside this arc give only its sub-windows; a touching neighbour may
          // share the last two beams.
          if (e >= 3) i = std::max(i, e - 3);
          break;
        }
      }
    }
  }
  // Most supporting points first; a window overlapping an accepted one is the same marble.
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    const auto na = a.end - a.begin, nb = b.end - b.begin;
    return na != nb ? na > nb : a.fixed.rms < b.fixed.rms;
  });
  std::vector<Candidate> chosen;
  for (const Candidate& c : candidates) {
    const bool taken = std::any_of(chosen.begin(), chosen.end(), [&](const Candidate& o) {
      // Two marbles side by side may share a beam or two at their contact.
      const std::size_t lo = std::max(c.begin, o.begin), hi = std::min(c.end, o.end);
      const bool overlap = o.segment == c.segment && hi > lo + 2;
      return overlap || (o.fixed.centre - c.fixed.centre).norm() < section;
    });
    if (!taken) chosen.push_back(c);
  }
  std::vector<LidarMarble> marbles;
  const double h = config.beam_height;
  for (Candidate& c : chosen) {
    // Refit without points that belong to a neighbour (e.g. a touching marble or wall).
    std::vector<Vec2> own;
    const double keep = 2.5 * std::max(config.noise_sigma, 0.005);
    for (std::size_t i = c.begin; i < c.end; ++i) {
      const Vec2& p = segments[c.segment][i].robot;
      if (std::abs((p - c.fixed.centre).norm() - section) <= keep) own.push_back(p);
    }
    if (own.size() >= min_points && own.size() < c.end - c.begin) {
      c.fixed = refineCircle(own, c.fixed, section);
      c.free_radius = refineCircle(own, c.fixed).radius;
    }
    LidarMarble m;
    m.robot = c.fixed.centre;
    m.world = toParent(robot, m.robot);
    m.range = m.robot.norm();
    m.bearing = std::atan2(m.robot.y(), m.robot.x());
    m.section_radius = c.free_radius;
    // ρ² = R² − (h − R)²  ⇒  R = (ρ² + h²) / 2h.
    m.sphere_radius = (c.free_radius * c.free_radius + h * h) / (2.0 * h);
    m.rms = c.fixed.rms;
    m.first_beam = segments[c.segment][c.begin].beam;
    m.last_beam = segments[c.segment][c.end - 1].beam;
    m.npoints = static_cast<int>(c.end - c.begin);
    marbles.push_back(m);
  }
  return marbles;
}

}  // namespace marblebot::perception
