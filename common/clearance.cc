#include "common/clearance.h"

#include <opencv2/imgproc.hpp>

namespace marblebot {

cv::Mat clearanceMetres(const GridMap& grid) {
  // One pixel of wall all round: everything outside the image is wall.
  cv::Mat free_mask(grid.height() + 2, grid.width() + 2, CV_8U, cv::Scalar(0));
  for (int row = 0; row < grid.height(); ++row) {
    auto* out = free_mask.ptr<std::uint8_t>(row + 1);
    for (int col = 0; col < grid.width(); ++col) {
      out[col + 1] = grid.at(Pixel{col, row}) == Cell::kFree ? 255 : 0;
    }
  }
  cv::Mat distance;
  cv::distanceTransform(free_mask, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  cv::Mat clearance = distance(cv::Rect(1, 1, grid.width(), grid.height())).clone();
  const float half = 0.5f, res = static_cast<float>(grid.resolution());
  clearance.forEach<float>([&](float& d, const int*) { d = d > 0.f ? (d - half) * res : 0.f; });
  return clearance;
}

double clearanceAt(const cv::Mat& clearance, const GridMap& grid, const Vec2& world) {
  const Pixel p = grid.worldToPixel(world);
  if (!grid.contains(p)) return 0.0;
  return clearance.at<float>(p.row, p.col);
}

}  // namespace marblebot
