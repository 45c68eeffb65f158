// Marbles in a camera frame (OpenCV). Blue pixels are segmented (the HSV test, computed from
// RGB); each external contour of the mask is a blob of one or more marbles. The outline of
// a sphere seen by a pinhole camera is a cone of rays around the direction of its centre,
// so the contour pixels are turned into unit rays and cones are fitted to them: three rays
// fix a cone (a plane n·d = cos β), hypotheses from contour triples are scored by inliers,
// the best is refined by least squares as the outline of a sphere resting on the floor (two
// parameters, perception/floor_sphere.h: a short arc fixes it, where a free cone's range
// can be off by metres), its inliers removed, and the search repeats on the rest of the
// contour, so two overlapping marbles give two cones. Contour pixels on the
// image border are left out (they are the border, not the marble), and points on straight
// occluding edges (a wall in front) are outliers to every cone. Off-axis marbles project
// to ellipses; the cone model is exact for them, a circle fit in pixels is not.
//
// Range from the cone's half-angle β and the known radius: D = R / sin β. A cone is a marble
// when its inliers are enough of its outline inside the image and the blue covers enough of
// its footprint there (both measured on the cone itself, ray by ray: an off-axis marble at
// the image's side is an ellipse far wider than a circle of radius fx·tan β), and when it
// hides no marble already accepted. A hypothesis the floor fit does not take keeps its free
// cone, whose centre must then agree with a sphere on the floor.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "common/geometry.h"
#include "perception/camera_frame.h"

namespace marblebot::perception {

struct CameraMarbleConfig {
  double sphere_radius = 0.5;  // m
  // HSV (OpenCV: H 0..180, S, V 0..255) of the marble blue (RGB 0, 0, 204 → H 120). The
  // hue window must lie within 90..150, where blue is the largest channel.
  int hue_min = 100, hue_max = 140, sat_min = 120, val_min = 25;
  int min_blob_area = 12;       // px
  double inlier_px = 1.2;       // contour-to-cone tolerance, px
  double edge_offset_px = 0.5;  // contour pixels lie inside the true edge by about this
  int min_inliers = 8;
  double min_support = 0.18;  // inliers / expected outline pixels
  double min_coverage =
      0.1;  // blue fraction of the cone's footprint in the image (walls may hide most)
  double height_tolerance = 0.06;  // m, + 4 % of the distance
  // m: with the outline known to about half a pixel, the range error is about
  // distance / (2 fx R / distance) ≈ distance / 277 of it at fx = 277 px: 5 % at 14 m for a
  // whole outline. A partial one (a marble cut by a wall or the image's side) far off is
  // measured much worse: on the tuning seeds 4 of 11 false detections lay at 11–12 m, and
  // 10 m lost overlapping far pairs (docs/benchmarks.md, "Camera, floor-constrained fit").
  double max_distance = 11.0;
  int max_per_blob = 6;
};

struct CameraMarble {
  Vec2 robot;                                // centre, robot frame
  Vec2 world;                                // centre, world frame
  double range = 0.0;                        // from the robot centre, m
  double bearing = 0.0;                      // from the robot heading, rad
  double distance = 0.0;                     // from the camera to the sphere centre, m
  double u = 0.0, v = 0.0, radius_px = 0.0;  // the fitted outline, approximately, for pictures
  int inliers = 0;
  bool touches_border = false;
};

// The blue test of `config` (its HSV window) on n RGB8 pixels: 255 where blue, else 0.
void blueMaskRow(const CameraMarbleConfig& config, const std::uint8_t* rgb, std::uint8_t* out,
                 int n);

// Positions on a closed contour of m points whose rays fix a cone hypothesis.
struct ContourTriple {
  std::uint32_t a, b, c;
};
void contourTriples(std::size_t m, std::vector<ContourTriple>* triples);

// Detects marbles; `robot` places them in the world. The object holds the image buffers
// and the per-blob work lists, reused from frame to frame (no allocation in steady state);
// one object per thread.
class CameraMarbleDetector {
 public:
  // Throws std::invalid_argument for a hue window outside 90..150.
  explicit CameraMarbleDetector(CameraMarbleConfig config = {});
  std::vector<CameraMarble> detect(const CameraFrame& frame, const Pose2D& robot);
  const CameraMarbleConfig& config() const { return config_; }

 private:
  using Ray = Eigen::Vector3d;  // camera frame: x forward, y left, z up
  struct Cone {
    Ray axis = Ray::UnitX();
    double beta = 0.0;  // half-angle, rad
  };

  void segment(const cv::Mat& rgb);
  void findBlobBoxes(const cv::Mat& rgb);
  void fitBlob(const CameraFrame& frame, const std::vector<cv::Point>& contour, const Pose2D& robot,
               std::vector<CameraMarble>* marbles);
  bool bestHypothesis(Cone* best);
  std::size_t countInliers(const Cone& cone, const std::vector<std::uint32_t>& among) const;
  void collectInliers(const Cone& cone, std::vector<std::uint32_t>* in) const;
  bool hidesAnAcceptedOutline(const Cone& cone) const;

  CameraMarbleConfig config_;
  double tolerance_ = 0.0, offset_ = 0.0;  // rad, for the frame being processed
  // Reused buffers.
  cv::Mat coarse_;               // blue mask of every second pixel of every second row
  cv::Mat mask_;                 // full-resolution blue mask, filled only around blobs
  std::vector<cv::Rect> boxes_;  // full-resolution boxes that hold whole blobs
  std::vector<std::vector<cv::Point>> contours_, coarse_contours_;
  std::vector<Ray> rays_;              // the blob's contour pixels off the border, as rays
  std::vector<std::uint32_t> active_;  // rays not yet taken by a cone, in contour order
  std::vector<std::uint32_t> sample_;  // the subset of active_ that scores hypotheses
  std::vector<std::uint32_t> inliers_, refined_inliers_;  // of the cone being refined
  std::vector<char> used_;
  std::vector<ContourTriple> triples_;
  struct AcceptedOutline {
    Cone cone;
    std::size_t begin, end;  // its inliers: accepted_inliers_[begin, end)
  };
  std::vector<AcceptedOutline> blob_accepted_;  // the blob's marbles so far
  std::vector<std::uint32_t> accepted_inliers_;
  std::vector<Eigen::Vector3d> accepted_centres_;
};

}  // namespace marblebot::perception
