#include "common/world_picture.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace marblebot {
namespace {

int cellScale(const World& world, int target_width) {
  return std::max(1, target_width / std::max(1, world.grid.width()));
}

}  // namespace

cv::Scalar roomColour(int label) {
  // Golden-angle hues, pastel: neighbours in label order look different.
  const double hue = std::fmod(label * 137.508, 360.0);
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue / 2.0, 70, 245));
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const auto c = bgr.at<cv::Vec3b>(0, 0);
  return {double(c[0]), double(c[1]), double(c[2])};
}

cv::Point pictureAt(const World& world, const cv::Mat& picture, const Vec2& p) {
  const double scale = static_cast<double>(picture.cols) / world.grid.width();
  const Vec2 o = world.grid.origin();
  return {static_cast<int>(std::lround((p.x() - o.x()) / world.grid.resolution() * scale)),
          static_cast<int>(
              std::lround(picture.rows - (p.y() - o.y()) / world.grid.resolution() * scale))};
}

cv::Scalar trailColour(double fraction) {
  const double f = std::clamp(fraction, 0.0, 1.0);
  return {0, 200 * (1 - f), 255 * f};
}

void drawTrail(cv::Mat& picture, const std::vector<Vec2>& path,
               const std::function<cv::Point(const Vec2&)>& at, int thickness) {
  for (std::size_t i = 1; i < path.size(); ++i) {
    cv::line(picture, at(path[i - 1]), at(path[i]),
             trailColour(static_cast<double>(i) / path.size()), thickness, cv::LINE_AA);
  }
}

void drawTrail(const World& world, cv::Mat& picture, const std::vector<Vec2>& path, int thickness) {
  drawTrail(
      picture, path, [&](const Vec2& p) { return pictureAt(world, picture, p); }, thickness);
}

int marblePixels(const World& world, const cv::Mat& picture) {
  return std::max(3, pictureAt(world, picture, Vec2(world.marbles.radius, 0)).x -
                         pictureAt(world, picture, Vec2(0, 0)).x);
}

cv::Mat drawWorld(const World& world, int target_width) {
  const GridMap& grid = world.grid;
  cv::Mat cells(grid.height(), grid.width(), CV_8UC3);
  for (int row = 0; row < grid.height(); ++row) {
    for (int col = 0; col < grid.width(); ++col) {
      const Pixel p{col, row};
      cv::Scalar colour(255, 255, 255);
      if (grid.at(p) == Cell::kOccupied) {
        colour = cv::Scalar(30, 30, 30);
      } else if (grid.at(p) == Cell::kUnknown) {
        colour = cv::Scalar(150, 150, 150);
      } else if (const int label = world.rooms.labelAt(p); label != 0) {
        colour = roomColour(label);
      }
      cells.at<cv::Vec3b>(row, col) =
          cv::Vec3b(uchar(colour[0]), uchar(colour[1]), uchar(colour[2]));
    }
  }
  const int scale = cellScale(world, target_width);
  cv::Mat picture;
  cv::resize(cells, picture, cv::Size(), scale, scale, cv::INTER_NEAREST);

  for (const Room& room : world.roomSummary()) {
    const std::string text = std::to_string(room.label);
    int baseline = 0;
    const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, 0.6, 2, &baseline);
    const cv::Point at = pictureAt(world, picture, room.centroid);
    cv::putText(picture, text, at + cv::Point(-size.width / 2, size.height / 2),
                cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(40, 40, 40), 2, cv::LINE_AA);
  }
  const Pose2D& s = world.robot_start;
  const double arrow = std::max(1.0, 0.03 * std::max(grid.widthMetres(), grid.heightMetres()));
  cv::arrowedLine(
      picture, pictureAt(world, picture, s.position()),
      pictureAt(world, picture, s.position() + arrow * Vec2(std::cos(s.theta), std::sin(s.theta))),
      cv::Scalar(0, 0, 220), 2, cv::LINE_AA, 0, 0.35);
  return picture;
}

}  // namespace marblebot
