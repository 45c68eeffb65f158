// Drawing a Scene: a frame (status bar on top, the map with every layer, a side panel
// with the camera inset, the room plan and a legend) and the end-of-run summary. The map
// picture comes from common/world_picture (walls, tinted and labelled rooms) when the
// world is known, else from perception's MAP.
#pragma once

#include <opencv2/core.hpp>
#include <optional>

#include "common/world.h"
#include "tools/viewer/scene.h"

namespace marblebot::viewer {

inline constexpr int kBarHeight = 30;      // the status bar above the map
inline constexpr int kPanelWidth = 340;    // the side panel right of the map
inline constexpr int kMinMapHeight = 600;  // frames are at least this tall below the bar

// World metres to pixels of the map picture (x east, y north; row 0 at the top).
struct MapView {
  Vec2 origin = Vec2::Zero();  // world point of the picture's bottom-left corner
  double px_per_m = 10.0;
  int rows = 0;
  cv::Point at(const Vec2& p) const;
};

class Painter {
 public:
  // The world's picture about `map_width` pixels wide.
  static Painter forWorld(const World& world, int map_width = 900);
  // Perception's occupancy grid, when no world is given.
  static Painter forMap(const occupancy_grid_t& map, int map_width = 900);

  cv::Mat frame(const Scene& scene) const;
  cv::Mat summary(const Scene& scene) const;
  cv::Size frameSize() const;
  const MapView& view() const { return view_; }
  // Where the map picture sits in a frame or summary.
  cv::Rect mapArea() const { return {0, kBarHeight, base_.cols, base_.rows}; }

 private:
  Painter(cv::Mat base, MapView view, double marble_radius)
      : base_(std::move(base)), view_(view), marble_radius_(marble_radius) {}
  cv::Mat canvas() const;  // bar + base + empty panel
  void drawLive(cv::Mat& map, const Scene& scene) const;
  int pixels(double metres) const;

  cv::Mat base_;
  MapView view_;
  double marble_radius_;
};

}  // namespace marblebot::viewer
