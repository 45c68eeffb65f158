// The perception evaluation's scoring rules, as pure functions of detections and ground
// truth (no rendering, no detectors), so each rule has a unit test
// (test/perception/perception_scoring_test.cc):
//  - one-to-one matching: a true marble matches at most one detection, a detection at most
//    one marble; a second detection of the same marble is a false positive;
//  - visibility from the sensor alone (beams or pixels on the marble), never from a
//    detector's parameters; glimpses (fewer) are counted apart;
//  - a false detection near a wall corner is a corner detection;
//  - line TP (visible walls matched by a line) and FP (lines matching no wall seen);
//  - the bound on line TP: one TLS fit to each wall's own noisy points (a perfect split).
#pragma once

#include <random>
#include <string>
#include <vector>

#include "perception/line_fit.h"
#include "tools/eval/perception_truth.h"

namespace marblebot::perception::eval {

// For each truth, the index of its detection (-1: missed); for each detection, the index
// of its truth (-1: false). Pairs are taken closest first, each within the truth's gate
// (greedy on distance: with gates below half the marble spacing it is the optimum).
struct Matching {
  std::vector<int> truth_to_detection;
  std::vector<int> detection_to_truth;
  int matched() const;
};
Matching matchOneToOne(const std::vector<Vec2>& truths, const std::vector<Vec2>& detections,
                       const std::vector<double>& gates);

// How much of a marble a sensor saw.
enum class Visibility { kUnseen, kGlimpse, kVisible };
// Lidar: visible with ≥ kLidarVisibleBeams noise-free beams on the marble and its centre
// within max_range of the robot; 1 .. kLidarVisibleBeams − 1 beams is a glimpse.
constexpr int kLidarVisibleBeams = 5;
constexpr double kLidarMaxRange = 8.0;  // m
Visibility lidarVisibility(int beams, double range);
// Camera: visible with ≥ kCameraVisiblePixels pixels of the marble in the frame and its
// centre within max_distance of the camera; fewer pixels is a glimpse.
constexpr int kCameraVisiblePixels = 20;
constexpr double kCameraMaxDistance = 10.0;  // m
Visibility cameraVisibility(int pixels, double distance);

// Match gates. Lidar: 0.3 m, below the marble radius. Camera: the radius plus the range
// error claimed for the camera (kCameraClaimedRangeError × distance); the evaluation
// prints the 95th percentile of the measured range error beside the claim.
constexpr double kLidarGate = 0.3;                 // m
constexpr double kCameraClaimedRangeError = 0.05;  // of the distance
double cameraGate(double marble_radius, double distance);

// Distance from `p` to the nearest corner (+inf without corners).
double nearestCornerDistance(const Vec2& p, const std::vector<Vec2>& corners);
constexpr double kCornerRadius = 1.0;  // m: a false detection this close to a corner is one

// A wall line as one sweep saw it (noise-free hits), in the robot frame.
struct WallView {
  Line line;          // the wall line, robot frame
  int beams = 0;      // noise-free hits on it
  double span = 0.0;  // m, extent of those hits along it
};
// Visible: ≥ 6 beams over ≥ 0.5 m; "long": seen over ≥ 1 m.
bool wallVisible(const WallView& wall);
bool wallLong(const WallView& wall);
WallView wallView(const Line& wall_robot, const std::vector<Vec2>& hits);

struct LineCounts {
  long visible = 0, found = 0;            // visible walls, and those matched by a line
  long long_visible = 0, long_found = 0;  // the same for walls seen over ≥ 1 m
  long detections = 0, false_lines = 0;   // lines, and lines matching no wall seen
  LineCounts& operator+=(const LineCounts& o);
};
constexpr double kLineMaxDr = 0.05;                  // m
constexpr double kLineMaxDalpha = 2.0 * M_PI / 180;  // rad
// Lines and walls in the robot frame (where the line was measured: in the world frame an
// angle error would be multiplied by the distance from the world origin into r).
LineCounts scoreLines(const std::vector<Line>& lines, const std::vector<WallView>& walls);

// The line an ideal extractor would give for one wall: its noise-free hits (robot frame),
// each moved along its beam from `mount` by a N(0, sigma) range error as the lidar's noise
// moves it, and fitted by total least squares. Scored with scoreLines, the lines of all
// walls bound what any extractor can find at this noise under the match gate above: the
// gate, not the split, is what the fit of a short far wall misses at σ = 0.03 m.
Line idealWallFit(const std::vector<Vec2>& hits, const Vec2& mount, double sigma,
                  std::mt19937_64& rng);

// Ratios that read 0/0 as NaN (printed as such, never as a perfect score).
double ratio(long num, long den);

}  // namespace marblebot::perception::eval
