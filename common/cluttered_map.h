// Generated test maps that look like what SLAM builds of a real floor (issue 10): an
// office building at 0.05 m/px with rooms off a corridor, chamfered corners and diagonal
// partitions, furniture (desks, tables drawn as legs, chairs as leg dots, shelves,
// cabinets, pillars, boxes), walls drawn a little off axis, ragged wall edges, an unknown
// fringe and speckle; and a tiny walled arena. Both are seeded: the same parameters and
// seed give the same image, pixel for pixel, from the same compiler (common/rng.h, OpenCV's
// integer rasterisers); clang-14 at -O1 draws another image than GCC from the same seed
// (test/common/cluttered_map_test.cc).
//
// The images use map_server's SLAM grey levels: 254 free, 0 occupied, 205 unknown
// (outside the building). Every place a marble could spawn (clearance above the marble
// radius) is reachable by the robot from the start: furniture that would cut such a
// place off is not placed, and the final map is checked.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>

#include "common/geometry.h"

namespace marblebot {

inline constexpr std::uint8_t kSlamFree = 254;
inline constexpr std::uint8_t kSlamOccupied = 0;
inline constexpr std::uint8_t kSlamUnknown = 205;

struct ClutteredMapParams {
  int width = 1200;          // px
  int height = 1000;         // px
  double resolution = 0.05;  // m/px
  std::uint64_t seed = 1;
  double robot_clearance = 0.3;  // m: free space the robot's config space needs
  double marble_radius = 0.5;    // m: places with more clearance must be reachable
  double ragged = 1.0;           // scale of the edge noise (0 = clean edges)
};

struct GeneratedMap {
  cv::Mat image;  // CV_8U, 254 / 0 / 205
  double resolution = 0.05;
  Vec2 origin;            // world position of the lower-left corner (image centre at 0, 0)
  Pose2D robot_start;     // world frame
  int rooms = 0;          // rooms drawn (the map carries no labels)
  int furniture = 0;      // items placed
  int rejected = 0;       // items not placed because they cut off a marble place
  cv::Point start_px;     // the start's pixel
  bool reachable = true;  // every marble place reachable from the start (see above)
};

// The cluttered office floor. `reachable` is false if the finished map leaves a marble
// place cut off after all (the edge noise can; the tool refuses such a seed).
GeneratedMap makeClutteredMap(const ClutteredMapParams& params);

// A walled arena: inner size width x height metres, walls `wall` thick, clean edges.
GeneratedMap makeArena(double width = 4.0, double height = 3.0, double resolution = 0.05,
                       double wall = 0.1);

// Whether every free cell with clearance above marble_radius lies in the start's
// connected component of cells with clearance >= robot_clearance.
bool marblePlacesReachable(const cv::Mat& image, double resolution, cv::Point start_px,
                           double robot_clearance, double marble_radius);

// The marble places (clearance above marble_radius) that are not in that component.
cv::Mat cutOffMarblePlaces(const cv::Mat& image, double resolution, cv::Point start_px,
                           double robot_clearance, double marble_radius);

// The world YAML (map_server keys + marblebot extensions) for a generated map.
std::string generatedWorldYaml(const GeneratedMap& map, const std::string& image_file,
                               const std::string& comment, int marble_count);

}  // namespace marblebot
