// A world: the map (occupancy grid), its rooms, and what the simulator needs to populate
// it. Loaded from the map_server YAML of DESIGN.md with its extensions, or from a bare
// floor-plan image with a resolution and an origin (Gazebo style).
//
// The robot stack may read map, rooms, wall height and robot start; marble positions and
// spawn weights are the simulator's business only.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/geometry.h"
#include "common/grid_map.h"
#include "common/marble_capacity.h"

namespace marblebot {

// Room labels (one grey level per room, 0 = no room), the same size as the map.
class RoomMap {
 public:
  RoomMap() = default;
  RoomMap(int width, int height, std::vector<std::uint8_t> labels);

  bool empty() const { return labels_.empty(); }
  // 0 outside the image or where no room is labelled.
  int labelAt(Pixel p) const;
  // The distinct labels present, ascending, without 0.
  const std::vector<int>& labels() const { return present_; }
  const std::vector<std::uint8_t>& data() const { return labels_; }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> labels_;
  std::vector<int> present_;
};

struct MarbleSpec {
  int count = 20;
  double radius = 0.5;                            // m
  std::array<std::uint8_t, 3> colour{0, 0, 204};  // RGB
  std::map<int, double> spawn_weights;            // room label -> weight; empty = uniform by area
};

struct Room {
  int label = 0;
  double area = 0.0;  // free area, m²
  Vec2 centroid;      // of the room's free cells
};

struct World {
  std::string name;    // file stem, e.g. "bigworld"
  std::string source;  // the file it was loaded from
  GridMap grid;
  RoomMap rooms;
  double wall_height = 2.0;  // m
  Pose2D robot_start;
  MarbleSpec marbles;

  // 0 when the point is in no room.
  int roomAt(const Vec2& world) const;
  bool isFree(const Vec2& world) const { return grid.isFree(world); }
  // Free cells per room label, with area and centroid (labels ascending).
  std::vector<Room> roomSummary() const;
};

// The rules the loader checks the marble count with: the world's radius, its robot start
// and the default start keep-out (0.6 m). marbleCapacity(world.grid, marbleFit(world)) is
// how many fit (common/marble_capacity.h).
MarbleFit marbleFit(const World& world);

// The conventions of the original course setup, for bare floor plans.
inline constexpr double kReferenceResolution = 0.7056;  // m/px, 2 × 25.4 / 72 rounded

// Loads a world from a map_server YAML (".yaml"/".yml") or a bare floor-plan image.
// Throws InputError naming the file and the field on any bad input.
World loadWorld(const std::string& path);

// Loads a bare floor-plan image: white free, black wall. Without an origin, the image
// centre is the world origin (the Gazebo convention of the reference worlds).
World loadFloorPlan(const std::string& image_path, double resolution,
                    std::optional<Vec2> origin = std::nullopt);

}  // namespace marblebot
