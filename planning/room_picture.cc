#include "planning/room_picture.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "common/world_picture.h"

namespace marblebot::planning {
namespace {

cv::Point at(const GridMap& grid, int scale, const Vec2& p) {
  const Pixel px = grid.worldToPixel(p);
  return {px.col * scale + scale / 2, px.row * scale + scale / 2};
}

void labelText(cv::Mat& image, const std::string& text, cv::Point centre, double size) {
  int baseline = 0;
  const cv::Size box = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, size, 2, &baseline);
  const cv::Point origin(centre.x - box.width / 2, centre.y + box.height / 2);
  cv::putText(image, text, origin, cv::FONT_HERSHEY_SIMPLEX, size, cv::Scalar(255, 255, 255), 4,
              cv::LINE_AA);
  cv::putText(image, text, origin, cv::FONT_HERSHEY_SIMPLEX, size, cv::Scalar(0, 0, 0), 2,
              cv::LINE_AA);
}

}  // namespace

cv::Mat drawRoomGraph(const RoomGraph& graph, int target_width, const std::string& title) {
  const GridMap& grid = graph.grid();
  const int scale = std::max(1, target_width / std::max(1, grid.width()));
  cv::Mat cells(grid.height(), grid.width(), CV_8UC3);
  for (int r = 0; r < grid.height(); ++r) {
    for (int c = 0; c < grid.width(); ++c) {
      const int label = graph.labels().at<int>(r, c);
      cv::Vec3b colour(0, 0, 0);
      if (label > 0) {
        const cv::Scalar s = roomColour(label);
        colour =
            cv::Vec3b(static_cast<uchar>(s[0]), static_cast<uchar>(s[1]), static_cast<uchar>(s[2]));
      } else if (grid.at(Pixel{c, r}) == Cell::kFree) {
        colour = cv::Vec3b(160, 160, 160);
      }
      cells.at<cv::Vec3b>(r, c) = colour;
    }
  }
  cv::Mat image;
  cv::resize(cells, image, cv::Size(), scale, scale, cv::INTER_NEAREST);
  const int thick = std::max(1, image.cols / 600);
  for (const auto& d : graph.doorways()) {
    const cv::Point door = at(grid, scale, d.position);
    for (int label : {d.room_a, d.room_b}) {
      cv::line(image, door, at(grid, scale, graph.room(label)->interior), cv::Scalar(40, 40, 40),
               thick, cv::LINE_AA);
    }
    cv::circle(image, door, 3 * thick, cv::Scalar(255, 255, 255), cv::FILLED, cv::LINE_AA);
    cv::circle(image, door, 3 * thick, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  const double text = 0.4 + image.cols / 2400.0;
  for (const auto& room : graph.rooms()) {
    labelText(image, std::to_string(room.label), at(grid, scale, room.interior), text);
  }
  if (!title.empty()) {
    cv::putText(image, title, cv::Point(8, 8 + static_cast<int>(24 * text)),
                cv::FONT_HERSHEY_SIMPLEX, text, cv::Scalar(0, 0, 255), 2, cv::LINE_AA);
  }
  return image;
}

}  // namespace marblebot::planning
