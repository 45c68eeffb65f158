// Helpers for the room tests: small maps drawn in memory, and the project worlds.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "common/grid_map.h"
#include "common/rng.h"
#include "common/world.h"

namespace marblebot::planning::testing {

inline constexpr const char* kProjectWorlds[] = {"smallworld", "fiveroom", "bigworld"};

// Labels 0..labels on a w × h image (CV_32S) for the property tests: `rectangles` of
// random labels painted over each other (a label may end up in several pieces, or in none),
// then each cell set to 0 with probability `zero_share`.
inline cv::Mat paintedLabels(std::mt19937_64& rng, int w, int h, int labels, int rectangles,
                             double zero_share) {
  auto below = [&](int n) {
    return static_cast<int>(uniformIndex(rng, static_cast<std::uint64_t>(n)));
  };
  cv::Mat out(h, w, CV_32S, cv::Scalar(0));
  for (int k = 0; k < rectangles; ++k) {
    const int x = below(w), y = below(h);
    const int rw = 1 + below(w - x), rh = 1 + below(h - y);
    out(cv::Rect(x, y, rw, rh)).setTo(1 + below(labels));
  }
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      if (uniform01(rng) < zero_share) out.at<int>(r, c) = 0;
    }
  }
  return out;
}

inline std::string projectPath(const std::string& relative) {
  return std::string(MARBLEBOT_SOURCE_DIR) + "/" + relative;
}

inline World loadProjectWorld(const std::string& name) {
  return loadWorld(projectPath("worlds/" + name + ".yaml"));
}

// A grid from an image (255 free, anything else wall), lower-left corner at the origin.
inline GridMap gridFromImage(const cv::Mat& image, double resolution = 0.1) {
  std::vector<Cell> cells;
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols; ++c) {
      cells.push_back(image.at<std::uint8_t>(r, c) == 255 ? Cell::kFree : Cell::kOccupied);
    }
  }
  return GridMap(image.cols, image.rows, resolution, Vec2::Zero(), std::move(cells));
}

// Two 6 x 5 m rooms side by side (0.1 m/px, walls 0.2 m), joined by a doorway `door_px`
// cells wide in the middle of the dividing wall; labels 1 (west) and 2 (east).
struct TwoRooms {
  cv::Mat map;     // CV_8U, 255 free
  cv::Mat labels;  // CV_8U
};

inline TwoRooms twoRooms(int door_px = 20) {
  TwoRooms t;
  t.map = cv::Mat(54, 124, CV_8U, cv::Scalar(0));
  t.map(cv::Rect(2, 2, 120, 50)).setTo(255);
  t.map(cv::Rect(61, 2, 2, 50)).setTo(0);                        // the dividing wall
  t.map(cv::Rect(61, 27 - door_px / 2, 2, door_px)).setTo(255);  // the doorway
  t.labels = cv::Mat(t.map.size(), CV_8U, cv::Scalar(0));
  t.labels(cv::Rect(0, 0, 62, 54)).setTo(1);
  t.labels(cv::Rect(62, 0, 62, 54)).setTo(2);
  t.labels.setTo(0, t.map != 255);
  return t;
}

}  // namespace marblebot::planning::testing
