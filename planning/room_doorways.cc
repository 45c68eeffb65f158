#include "planning/room_doorways.h"

#include <algorithm>
#include <map>
#include <opencv2/imgproc.hpp>
#include <utility>

namespace marblebot::planning {
namespace {

using RoomPair = std::pair<int, int>;

// Marks both cells of every 4-neighbour pair whose labels differ (both rooms), per pair.
std::map<RoomPair, cv::Mat> boundaryMasks(const cv::Mat& labels) {
  std::map<RoomPair, cv::Mat> masks;
  auto mark = [&](int a, int b, int r0, int c0, int r1, int c1) {
    const RoomPair key{std::min(a, b), std::max(a, b)};
    cv::Mat& m = masks[key];
    if (m.empty()) m = cv::Mat(labels.size(), CV_8U, cv::Scalar(0));
    m.at<std::uint8_t>(r0, c0) = 255;
    m.at<std::uint8_t>(r1, c1) = 255;
  };
  for (int r = 0; r < labels.rows; ++r) {
    for (int c = 0; c < labels.cols; ++c) {
      const int a = labels.at<int>(r, c);
      if (a == 0) continue;
      if (c + 1 < labels.cols) {
        const int b = labels.at<int>(r, c + 1);
        if (b != 0 && b != a) mark(a, b, r, c, r, c + 1);
      }
      if (r + 1 < labels.rows) {
        const int b = labels.at<int>(r + 1, c);
        if (b != 0 && b != a) mark(a, b, r, c, r + 1, c);
      }
    }
  }
  return masks;
}

}  // namespace

std::vector<Doorway> findDoorways(const cv::Mat& labels, const GridMap& grid) {
  std::vector<Doorway> doorways;
  for (const auto& [rooms, mask] : boundaryMasks(labels)) {
    cv::Mat parts, stats, centroids;
    const int n = cv::connectedComponentsWithStats(mask, parts, stats, centroids, 8, CV_32S);
    for (int k = 1; k < n; ++k) {
      Doorway d;
      d.room_a = rooms.first;
      d.room_b = rooms.second;
      // The centroid of the boundary cells, in world metres (column/row are cell centres).
      const double col = centroids.at<double>(k, 0), row = centroids.at<double>(k, 1);
      const Vec2 corner = grid.pixelCentre(Pixel{0, 0});
      d.position = corner + Vec2(col * grid.resolution(), -row * grid.resolution());
      const int length =
          std::max(stats.at<int>(k, cv::CC_STAT_WIDTH), stats.at<int>(k, cv::CC_STAT_HEIGHT));
      d.width = length * grid.resolution();
      doorways.push_back(d);
    }
  }
  std::sort(doorways.begin(), doorways.end(), [](const Doorway& x, const Doorway& y) {
    if (x.room_a != y.room_a) return x.room_a < y.room_a;
    if (x.room_b != y.room_b) return x.room_b < y.room_b;
    if (x.position.y() != y.position.y()) return x.position.y() > y.position.y();
    return x.position.x() < y.position.x();
  });
  return doorways;
}

}  // namespace marblebot::planning
