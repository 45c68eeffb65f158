#include "perception/camera_marbles.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <stdexcept>

#include "perception/camera_cone.h"
#include "perception/floor_sphere.h"

namespace marblebot::perception {
namespace {

// Hypotheses are scored on at most this many of the blob's remaining contour rays, spread
// evenly along it, and the best few by that score are counted again on all of them. A blob
// with up to twice as many rays is scored on all of them (the sample is every ray); on a
// larger one the sample's count can rank two nearly equal hypotheses the other way, which
// the least-squares refinement that follows evens out.
constexpr std::size_t kScoreRays = 96;
constexpr std::size_t kRescored = 4;
// The floor-constrained refinement of a hypothesis is kept when it holds at least this share
// of the hypothesis's inliers: a model with one parameter fewer fits the pixel staircase a
// little worse than a free cone does (on the tuning seeds the free cone kept on a loss of one
// inlier was off by 9 % in range where the floor fit was off by 2 %).
constexpr double kFloorFitKeeps = 0.8;
}  // namespace

// The contour triples: from every stride-th position (about 48 starts), the positions a
// gap and two gaps further along, at four gaps (a third, a sixth, a twelfth and a
// twenty-fourth of the contour), so both a whole outline and a short visible arc (an
// eighth of the contour holds whole triples) get hypotheses on them.
void contourTriples(std::size_t m, std::vector<ContourTriple>* triples) {
  constexpr std::array<std::size_t, 4> kGapDivisors = {3, 6, 12, 24};
  constexpr std::size_t kStarts = 48;
  triples->clear();
  const std::size_t stride = std::max<std::size_t>(1, m / kStarts);
  for (std::size_t divisor : kGapDivisors) {
    const std::size_t gap = m / divisor;
    if (gap < 2) continue;  // adjacent pixels fix no cone
    for (std::size_t i = 0; i < m; i += stride) {
      triples->push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>((i + gap) % m),
                          static_cast<std::uint32_t>((i + 2 * gap) % m)});
    }
  }
}

CameraMarbleDetector::CameraMarbleDetector(CameraMarbleConfig config) : config_(config) {
  if (config_.hue_min < 90 || config_.hue_max > 150 || config_.hue_min > config_.hue_max) {
    throw std::invalid_argument("camera marbles: the hue window " +
                                std::to_string(config_.hue_min) + ".." +
                                std::to_string(config_.hue_max) + " is not within 90..150");
  }
}

namespace {

// OpenCV's HSV test (cvtColor to HSV, then inRange) without the conversion: a hue in 90..150
// means blue is the largest channel, and then V = b, S = 255 (b − min) / b and
// H = 120 + 30 (r − g) / (b − min), so the window is a pair of integer inequalities. The
// same pixels as OpenCV's but for its rounding of H and S to integers at the window's edges
// (the renderer's blue is far from them).
bool isBlue(const CameraMarbleConfig& c, const std::uint8_t* p) {
  const int r = p[0], g = p[1], b = p[2];
  const int lo = std::min(r, g);
  if (b < std::max(r, g) || b < c.val_min || b == lo) return false;
  const int chroma = b - lo;
  if (255 * chroma < c.sat_min * b) return false;
  const int hue = 30 * (r - g);  // (H − 120) · chroma
  return (c.hue_min - 120) * chroma <= hue && hue <= (c.hue_max - 120) * chroma;
}

}  // namespace

// isBlue for 16 pixels at a time with OpenCV's universal intrinsics (SSE2 on x86-64, NEON
// on ARM): the same inequalities, the products in 16 bits (they stay below 65536). About
// ten times faster than cvtColor + inRange; the tail of the row in scalar.
void blueMaskRow(const CameraMarbleConfig& config, const std::uint8_t* rgb, std::uint8_t* out,
                 int n) {
  int x = 0;
#if CV_SIMD128
  using cv::v_uint16x8, cv::v_int16x8, cv::v_uint8x16;
  const v_uint8x16 val_min = cv::v_setall_u8(static_cast<uchar>(config.val_min));
  const v_uint8x16 zero = cv::v_setzero_u8();
  const v_uint16x8 k255 = cv::v_setall_u16(255);
  const v_uint16x8 sat_min = cv::v_setall_u16(static_cast<ushort>(config.sat_min));
  const v_int16x8 k30 = cv::v_setall_s16(30);
  const v_int16x8 hue_lo = cv::v_setall_s16(static_cast<short>(config.hue_min - 120));
  const v_int16x8 hue_hi = cv::v_setall_s16(static_cast<short>(config.hue_max - 120));
  for (; x + 16 <= n; x += 16) {
    v_uint8x16 r, g, b;
    cv::v_load_deinterleave(rgb + 3 * x, r, g, b);
    const v_uint8x16 chroma = b - cv::v_min(r, g);  // saturating: 0 when b is not the largest
    v_uint8x16 ok = (b >= cv::v_max(r, g)) & (b >= val_min) & (chroma > zero);
    v_uint16x8 c16[2], b16[2], r16[2], g16[2], half[2];
    cv::v_expand(chroma, c16[0], c16[1]);
    cv::v_expand(b, b16[0], b16[1]);
    cv::v_expand(r, r16[0], r16[1]);
    cv::v_expand(g, g16[0], g16[1]);
    for (int k = 0; k < 2; ++k) {
      const v_uint16x8 saturated = cv::v_mul_wrap(c16[k], k255) >= cv::v_mul_wrap(b16[k], sat_min);
      const v_int16x8 c = cv::v_reinterpret_as_s16(c16[k]);
      const v_int16x8 hue =
          cv::v_mul_wrap(cv::v_reinterpret_as_s16(r16[k]) - cv::v_reinterpret_as_s16(g16[k]), k30);
      const v_int16x8 in_window =
          (cv::v_mul_wrap(hue_lo, c) <= hue) & (hue <= cv::v_mul_wrap(hue_hi, c));
      half[k] = saturated & cv::v_reinterpret_as_u16(in_window);
    }
    cv::v_store(out + x, ok & cv::v_pack_b(half[0], half[1]));
  }
#endif
  for (; x < n; ++x) out[x] = isBlue(config, rgb + 3 * x) ? 255 : 0;
}

// The blue mask at full resolution, computed only where it can be blue. First every fourth
// row (a quarter of the work, and of the memory read): a blob that spans four rows in some
// column has a pixel there, so only blobs less than four pixels tall are missed (a marble
// within max_distance is 23 pixels tall; a wall edge cuts marbles into vertical slivers,
// which are kept). Each blob of that coarse mask gives a box at full resolution, grown
// until no blue pixel lies on its rim: an 8-connected blob that left the box would cross
// the rim, so the box then holds the whole blob and its contour is that of the full mask.
constexpr int kCoarseRows = 4;

void CameraMarbleDetector::segment(const cv::Mat& rgb) {
  coarse_.create((rgb.rows + kCoarseRows - 1) / kCoarseRows, rgb.cols, CV_8U);
  for (int y = 0; y < coarse_.rows; ++y) {
    const std::uint8_t* in = rgb.ptr<std::uint8_t>(kCoarseRows * y);
    std::uint8_t* out = coarse_.ptr<std::uint8_t>(y);
    blueMaskRow(config_, in, out, coarse_.cols);
  }
  mask_.create(rgb.rows, rgb.cols, CV_8U);
  mask_.setTo(0);
  findBlobBoxes(rgb);
}

void CameraMarbleDetector::findBlobBoxes(const cv::Mat& rgb) {
  const cv::Rect image(0, 0, rgb.cols, rgb.rows);
  auto fill = [&](const cv::Rect& box) {
    for (int y = box.y; y < box.y + box.height; ++y) {
      const std::uint8_t* in = rgb.ptr<std::uint8_t>(y);
      std::uint8_t* out = mask_.ptr<std::uint8_t>(y);
      blueMaskRow(config_, in + 3 * box.x, out + box.x, box.width);
    }
  };
  auto blueIn = [&](const cv::Rect& r) { return cv::countNonZero(mask_(r)) > 0; };
  cv::findContours(coarse_, coarse_contours_, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  boxes_.clear();
  for (const auto& c : coarse_contours_) {
    // Coarse pixel (x, y) is full pixel (x, 4y): the box reaches the rows between.
    const cv::Rect r = cv::boundingRect(c);
    cv::Rect box = cv::Rect(r.x - 1, kCoarseRows * r.y - kCoarseRows + 1, r.width + 2,
                            kCoarseRows * (r.height + 1) - 1) &
                   image;
    for (;;) {
      fill(box);
      // Grow each side (not at the image border) whose rim has a blue pixel.
      const int grow = 4;
      int left = 0, top = 0, right = 0, bottom = 0;
      if (box.x > 0 && blueIn({box.x, box.y, 1, box.height})) left = grow;
      if (box.y > 0 && blueIn({box.x, box.y, box.width, 1})) top = grow;
      if (box.br().x < image.width && blueIn({box.br().x - 1, box.y, 1, box.height})) right = grow;
      if (box.br().y < image.height && blueIn({box.x, box.br().y - 1, box.width, 1})) bottom = grow;
      if (left + top + right + bottom == 0) break;
      box =
          cv::Rect(box.x - left, box.y - top, box.width + left + right, box.height + top + bottom) &
          image;
    }
    boxes_.push_back(box);
  }
}

std::size_t CameraMarbleDetector::countInliers(const Cone& cone,
                                               const std::vector<std::uint32_t>& among) const {
  // |angle − β| < tolerance as a test on the cosine, cos(β + tol) < d·axis < cos(β − tol):
  // the same rays (acos is decreasing) without an acos per ray.
  const double lo = std::cos(cone.beta + tolerance_);
  const double hi = cone.beta > tolerance_ ? std::cos(cone.beta - tolerance_) : 2.0;
  std::size_t n = 0;
  for (std::uint32_t i : among) {
    const double d = rays_[i].dot(cone.axis);
    n += d > lo && d < hi;
  }
  return n;
}

void CameraMarbleDetector::collectInliers(const Cone& cone, std::vector<std::uint32_t>* in) const {
  const double lo = std::cos(cone.beta + tolerance_);
  const double hi = cone.beta > tolerance_ ? std::cos(cone.beta - tolerance_) : 2.0;
  in->clear();
  for (std::uint32_t i : active_) {
    const double d = rays_[i].dot(cone.axis);
    if (d > lo && d < hi) in->push_back(i);
  }
}

// The best cone through triples of the remaining contour (active_), by its inliers among
// them; false when none has min_inliers.
bool CameraMarbleDetector::bestHypothesis(Cone* best) {
  const std::size_t m = active_.size();
  const std::size_t every = std::max<std::size_t>(1, m / kScoreRays);
  sample_.clear();
  for (std::size_t i = 0; i < m; i += every) sample_.push_back(active_[i]);

  // The best few by their count on the sample, earlier hypotheses first among equals.
  struct Candidate {
    Cone cone;
    std::size_t count;
  };
  std::array<Candidate, kRescored> top{};
  std::size_t kept = 0;
  contourTriples(m, &triples_);
  for (const ContourTriple& t : triples_) {
    const auto fit = coneThrough(rays_[active_[t.a]], rays_[active_[t.b]], rays_[active_[t.c]]);
    if (!fit) continue;
    const double distance = config_.sphere_radius / std::sin(fit->beta + offset_);
    if (distance > config_.max_distance || distance < config_.sphere_radius) continue;
    const Cone cone{fit->axis, fit->beta};
    const std::size_t count = countInliers(cone, sample_);
    std::size_t at = kept;
    while (at > 0 && top[at - 1].count < count) --at;
    if (at == kRescored) continue;
    for (std::size_t k = std::min(kept, kRescored - 1); k > at; --k) top[k] = top[k - 1];
    top[at] = {cone, count};
    kept = std::min(kept + 1, kRescored);
  }
  std::size_t best_count = 0;
  for (std::size_t k = 0; k < kept; ++k) {
    const std::size_t count = every == 1 ? top[k].count : countInliers(top[k].cone, active_);
    if (count > best_count) *best = top[k].cone, best_count = count;
  }
  return best_count >= static_cast<std::size_t>(std::max(config_.min_inliers, 1));
}

// A nearer marble in front of an accepted one hides the part of its outline inside its own
// outline; when that holds more than a fifth of the accepted outline's inliers, which were
// seen, the nearer one is not there (it is a fit to what the accepted one left of the
// blob's contour).
bool CameraMarbleDetector::hidesAnAcceptedOutline(const Cone& cone) const {
  constexpr double kHiddenShare = 0.2;
  const double inner = std::cos(std::max(0.0, cone.beta - tolerance_));
  for (const AcceptedOutline& a : blob_accepted_) {
    if (!(cone.beta > a.cone.beta)) continue;  // not nearer
    std::size_t hidden = 0;
    for (std::size_t k = a.begin; k < a.end; ++k) {
      hidden += rays_[accepted_inliers_[k]].dot(cone.axis) > inner;
    }
    if (hidden > kHiddenShare * static_cast<double>(a.end - a.begin)) return true;
  }
  return false;
}

void CameraMarbleDetector::fitBlob(const CameraFrame& frame, const std::vector<cv::Point>& contour,
                                   const Pose2D& robot, std::vector<CameraMarble>* marbles) {
  rays_.clear();
  for (const cv::Point& p : contour) {
    const bool border = p.x <= 0 || p.y <= 0 || p.x >= frame.width - 1 || p.y >= frame.height - 1;
    if (!border) rays_.push_back(pixelRay(frame, p.x, p.y));
  }
  const bool touches_border = rays_.size() < contour.size();
  used_.assign(rays_.size(), 0);
  blob_accepted_.clear();
  accepted_inliers_.clear();
  const double rise = config_.sphere_radius - frame.mount_height;  // centre above the camera
  const FloorSphere floor{config_.sphere_radius, rise};
  for (int found = 0; found < config_.max_per_blob; ++found) {
    active_.clear();
    for (std::uint32_t i = 0; i < rays_.size(); ++i) {
      if (!used_[i]) active_.push_back(i);
    }
    Cone best;
    if (active_.size() < 3 || !bestHypothesis(&best)) break;
    // Refine on the inliers twice (the inlier set settles quickly).
    collectInliers(best, &inliers_);
    Eigen::Vector3d floor_centre =
        (config_.sphere_radius / std::sin(best.beta + offset_)) * best.axis;
    for (int round = 0; round < 2; ++round) {
      if (!refineFloorSphere(floor, rays_, inliers_, offset_, &floor_centre)) break;
      const Cone cone{floor_centre.normalized(),
                      floorSphereHalfAngle(floor, floor_centre, offset_)};
      collectInliers(cone, &refined_inliers_);
      const double keeps = round == 0 ? kFloorFitKeeps : 1.0;
      if (static_cast<double>(refined_inliers_.size()) < keeps * inliers_.size()) break;
      best = cone;
      std::swap(inliers_, refined_inliers_);
    }
    for (std::uint32_t i : inliers_) used_[i] = 1;

    const double beta = best.beta + offset_;
    const double distance = config_.sphere_radius / std::sin(beta);
    const Eigen::Vector3d centre = distance * best.axis;
    double u = 0, v = 0, radius_px = 0;
    projectCone(frame, best.axis, beta, &u, &v, &radius_px);
    // Support is judged against the part of the outline inside the image.
    const OutlineInImage outline = outlineInImage(frame, best.axis, beta);
    const double expected_outline = 0.9 * outline.length;
    const bool supported =
        static_cast<double>(inliers_.size()) >= config_.min_support * expected_outline;
    const bool on_floor = std::abs(centre.z() - rise) <= config_.height_tolerance + 0.04 * distance;
    // A second sphere within an accepted one, or a nearer one that would hide an accepted
    // one's outline, is the outline of no marble.
    const bool duplicate =
        std::any_of(accepted_centres_.begin(), accepted_centres_.end(),
                    [&](const auto& c) { return (c - centre).norm() < config_.sphere_radius; }) ||
        hidesAnAcceptedOutline(Cone{best.axis, beta});
    if (!supported || !on_floor || duplicate || distance > config_.max_distance ||
        coverage(frame, mask_, best.axis, beta, outline.box) < config_.min_coverage) {
      continue;  // its inliers stay used: they cannot seed a better cone
    }
    accepted_centres_.push_back(centre);
    blob_accepted_.push_back({Cone{best.axis, beta}, accepted_inliers_.size(),
                              accepted_inliers_.size() + inliers_.size()});
    accepted_inliers_.insert(accepted_inliers_.end(), inliers_.begin(), inliers_.end());
    CameraMarble m;
    m.robot = Vec2(frame.mount_x + centre.x(), centre.y());
    m.world = toParent(robot, m.robot);
    m.range = m.robot.norm();
    m.bearing = std::atan2(m.robot.y(), m.robot.x());
    m.distance = distance;
    m.u = u;
    m.v = v;
    m.radius_px = radius_px;
    m.inliers = static_cast<int>(inliers_.size());
    m.touches_border = touches_border;
    marbles->push_back(m);
  }
}

std::vector<CameraMarble> CameraMarbleDetector::detect(const CameraFrame& frame,
                                                       const Pose2D& robot) {
  std::vector<CameraMarble> marbles;
  if (frame.rgb == nullptr || frame.width <= 0 || frame.height <= 0) return marbles;
  const cv::Mat rgb(frame.height, frame.width, CV_8UC3, const_cast<std::uint8_t*>(frame.rgb),
                    static_cast<std::size_t>(frame.row_stride));
  segment(rgb);
  if (boxes_.empty()) return marbles;
  // One contour search over the boxes' union: outside the boxes the mask is 0, so these
  // are the contours of the whole mask.
  cv::Rect all = boxes_.front();
  for (const cv::Rect& box : boxes_) all |= box;
  cv::findContours(mask_(all), contours_, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, all.tl());

  tolerance_ = config_.inlier_px / frame.fx;
  offset_ = config_.edge_offset_px / frame.fx;
  accepted_centres_.clear();
  for (const auto& contour : contours_) {
    if (cv::contourArea(contour) < config_.min_blob_area) continue;
    fitBlob(frame, contour, robot, &marbles);
  }
  return marbles;
}

}  // namespace marblebot::perception
