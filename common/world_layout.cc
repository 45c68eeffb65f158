#include "common/world_layout.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "common/input_error.h"
#include "common/yaml_fields.h"

namespace marblebot {
namespace {

namespace fs = std::filesystem;

std::string metres(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// Converts layout metres (y north, origin lower-left) to pixels (rows from the top).
class PixelFrame {
 public:
  PixelFrame(int width, int height, double resolution)
      : width_(width), height_(height), resolution_(resolution) {}

  int col(double x) const { return static_cast<int>(std::llround(x / resolution_)); }
  int row(double y) const { return height_ - static_cast<int>(std::llround(y / resolution_)); }
  double x(int col) const { return col * resolution_; }
  double y(int row) const { return (height_ - row) * resolution_; }

  PixelRect rect(const YAML::Node& node, const std::string& file, const std::string& field) const {
    const auto v = readNumbers(node, file, field, 4);
    if (!(v[0] < v[2] && v[1] < v[3])) {
      throw InputError(file, field, "expected [x0, y0, x1, y1] with x0 < x1 and y0 < y1");
    }
    const PixelRect r{col(v[0]), row(v[3]), col(v[2]), row(v[1])};
    if (r.empty()) throw InputError(file, field, "smaller than a pixel");
    if (r.col0 < 0 || r.row0 < 0 || r.col1 > width_ || r.row1 > height_) {
      throw InputError(file, field,
                       "outside the world (" + metres(x(width_)) + " x " + metres(y(0)) + " m)");
    }
    return r;
  }

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_;
  int height_;
  double resolution_;
};

// A room's floor: its outline less half a wall on shared edges, a whole wall on the
// world's border (so the outer walls are as thick as the inner ones).
PixelRect interiorOf(const PixelRect& o, const PixelFrame& frame, int half) {
  return {o.col0 + (o.col0 == 0 ? 2 * half : half), o.row0 + (o.row0 == 0 ? 2 * half : half),
          o.col1 - (o.col1 == frame.width() ? 2 * half : half),
          o.row1 - (o.row1 == frame.height() ? 2 * half : half)};
}

int readHalfWall(const YAML::Node& root, const std::string& file, double resolution) {
  const double thickness = readNumber(root["wall_thickness"], file, "wall_thickness");
  const double half_pixels = thickness / (2.0 * resolution);
  const int half = static_cast<int>(std::llround(half_pixels));
  if (half < 1 || std::fabs(half_pixels - half) > 1e-6) {
    throw InputError(file, "wall_thickness",
                     "must be a positive even number of pixels (" + metres(2 * resolution) +
                         " m steps), got " + metres(thickness));
  }
  return half;
}

std::vector<LayoutRoom> readRooms(const YAML::Node& node, const std::string& file,
                                  const PixelFrame& frame, int half) {
  if (!node) throw InputError(file, "rooms", "missing");
  if (!node.IsSequence() || node.size() == 0) {
    throw InputError(file, "rooms", "expected a non-empty list of rooms");
  }
  std::vector<LayoutRoom> rooms;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string field = "rooms[" + std::to_string(i) + "]";
    const YAML::Node entry = node[i];
    if (!entry.IsMap()) throw InputError(file, field, "expected a mapping");
    rejectUnknownKeys(entry, {"label", "name", "rect"}, file, field + ".");
    LayoutRoom room;
    room.label = readInt(entry["label"], file, field + ".label");
    if (room.label < 1 || room.label > 255) {
      throw InputError(file, field + ".label", "must be 1..255");
    }
    for (const auto& other : rooms) {
      if (other.label == room.label) {
        throw InputError(file, field + ".label",
                         "label " + std::to_string(room.label) + " is used twice");
      }
    }
    if (entry["name"]) room.name = entry["name"].Scalar();
    room.outline = frame.rect(entry["rect"], file, field + ".rect");
    room.interior = interiorOf(room.outline, frame, half);
    if (room.interior.empty()) throw InputError(file, field + ".rect", "no floor inside its walls");
    for (const auto& other : rooms) {
      if (other.outline.overlaps(room.outline)) {
        throw InputError(file, field + ".rect", "overlaps room " + std::to_string(other.label));
      }
    }
    rooms.push_back(room);
  }
  return rooms;
}

const LayoutRoom& findRoom(const std::vector<LayoutRoom>& rooms, int label, const std::string& file,
                           const std::string& field) {
  for (const auto& room : rooms) {
    if (room.label == label) return room;
  }
  throw InputError(file, field, "no room with label " + std::to_string(label));
}

// The opening of a doorway at `at` (metres along the shared edge) with `width`, in the
// wall between rooms a and b; throws when they share no wall or the opening does not fit.
LayoutDoorway placeDoorway(const LayoutRoom& a, const LayoutRoom& b, double at, double width,
                           const PixelFrame& frame, int half, const std::string& file,
                           const std::string& field) {
  const PixelRect& oa = a.outline;
  const PixelRect& ob = b.outline;
  LayoutDoorway door;
  const bool rows_overlap = std::max(oa.row0, ob.row0) < std::min(oa.row1, ob.row1);
  const bool cols_overlap = std::max(oa.col0, ob.col0) < std::min(oa.col1, ob.col1);
  const LayoutRoom* first = nullptr;  // west or north
  const LayoutRoom* second = nullptr;
  if (rows_overlap && (oa.col1 == ob.col0 || ob.col1 == oa.col0)) {
    door.vertical_wall = true;
    first = oa.col1 == ob.col0 ? &a : &b;
    second = first == &a ? &b : &a;
    door.wall_line = first->outline.col1;
  } else if (cols_overlap && (oa.row1 == ob.row0 || ob.row1 == oa.row0)) {
    door.vertical_wall = false;
    first = oa.row1 == ob.row0 ? &a : &b;
    second = first == &a ? &b : &a;
    door.wall_line = first->outline.row1;
  } else {
    throw InputError(
        file, field + ".rooms",
        "rooms " + std::to_string(a.label) + " and " + std::to_string(b.label) + " share no wall");
  }
  door.room_a = first->label;
  door.room_b = second->label;

  // Along the wall the opening must stay within both rooms' floors (clear of the walls
  // that meet this one), so a doorway is never cut into a corner.
  const PixelRect& ia = first->interior;
  const PixelRect& ib = second->interior;
  int lo = 0, hi = 0, free_lo = 0, free_hi = 0;
  double free_lo_m = 0, free_hi_m = 0;
  if (door.vertical_wall) {
    lo = frame.row(at + width / 2);
    hi = frame.row(at - width / 2);
    free_lo = std::max(ia.row0, ib.row0);
    free_hi = std::min(ia.row1, ib.row1);
    free_lo_m = frame.y(free_hi);
    free_hi_m = frame.y(free_lo);
    door.opening = {door.wall_line - half, lo, door.wall_line + half, hi};
  } else {
    lo = frame.col(at - width / 2);
    hi = frame.col(at + width / 2);
    free_lo = std::max(ia.col0, ib.col0);
    free_hi = std::min(ia.col1, ib.col1);
    free_lo_m = frame.x(free_lo);
    free_hi_m = frame.x(free_hi);
    door.opening = {lo, door.wall_line - half, hi, door.wall_line + half};
  }
  if (lo >= hi) throw InputError(file, field + ".width", "narrower than a pixel");
  if (lo < free_lo || hi > free_hi) {
    throw InputError(file, field + ".at",
                     "the opening " + metres(at - width / 2) + ".." + metres(at + width / 2) +
                         " m does not fit on the wall rooms " + std::to_string(a.label) + " and " +
                         std::to_string(b.label) + " share (" + metres(free_lo_m) + ".." +
                         metres(free_hi_m) + " m)");
  }
  return door;
}

std::vector<LayoutDoorway> readDoorways(const YAML::Node& node, const std::string& file,
                                        const std::vector<LayoutRoom>& rooms,
                                        const PixelFrame& frame, int half) {
  std::vector<LayoutDoorway> doorways;
  if (!node) return doorways;
  if (!node.IsSequence()) throw InputError(file, "doorways", "expected a list of doorways");
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string field = "doorways[" + std::to_string(i) + "]";
    const YAML::Node entry = node[i];
    if (!entry.IsMap()) throw InputError(file, field, "expected a mapping");
    rejectUnknownKeys(entry, {"rooms", "at", "width"}, file, field + ".");
    const YAML::Node pair = entry["rooms"];
    if (!pair || !pair.IsSequence() || pair.size() != 2) {
      throw InputError(file, field + ".rooms", "expected two room labels");
    }
    const int label_a = readInt(pair[0], file, field + ".rooms[0]");
    const int label_b = readInt(pair[1], file, field + ".rooms[1]");
    if (label_a == label_b) {
      throw InputError(file, field + ".rooms", "a doorway joins two different rooms");
    }
    const LayoutRoom& a = findRoom(rooms, label_a, file, field + ".rooms[0]");
    const LayoutRoom& b = findRoom(rooms, label_b, file, field + ".rooms[1]");
    const double at = readNumber(entry["at"], file, field + ".at");
    const double width = readNumber(entry["width"], file, field + ".width");
    if (!(width > 0.0)) throw InputError(file, field + ".width", "must be > 0");
    doorways.push_back(placeDoorway(a, b, at, width, frame, half, file, field));
  }
  return doorways;
}

std::vector<PixelRect> readObstacles(const YAML::Node& node, const std::string& file,
                                     const std::vector<LayoutRoom>& rooms,
                                     const PixelFrame& frame) {
  std::vector<PixelRect> obstacles;
  if (!node) return obstacles;
  if (!node.IsSequence()) throw InputError(file, "obstacles", "expected a list of rectangles");
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string field = "obstacles[" + std::to_string(i) + "]";
    const PixelRect box = frame.rect(node[i], file, field);
    const bool inside = std::any_of(rooms.begin(), rooms.end(),
                                    [&](const LayoutRoom& r) { return r.interior.contains(box); });
    if (!inside) throw InputError(file, field, "not inside the floor of any one room");
    obstacles.push_back(box);
  }
  return obstacles;
}

cv::Rect cvRect(const PixelRect& r) { return {r.col0, r.row0, r.width(), r.height()}; }

}  // namespace

WorldLayout parseWorldLayout(const std::string& path) {
  const YAML::Node root = parseYamlFile(path);
  rejectUnknownKeys(
      root,
      {"size", "resolution", "wall_thickness", "rooms", "doorways", "obstacles", "description"},
      path, "");
  WorldLayout layout;
  layout.source = path;
  layout.resolution = readNumber(root["resolution"], path, "resolution");
  if (!(layout.resolution > 0.0)) throw InputError(path, "resolution", "must be > 0");
  const auto size = readNumbers(root["size"], path, "size", 2);
  if (!(size[0] > 0.0 && size[1] > 0.0)) throw InputError(path, "size", "must be > 0");
  layout.width = static_cast<int>(std::llround(size[0] / layout.resolution));
  layout.height = static_cast<int>(std::llround(size[1] / layout.resolution));
  if (layout.width < 1 || layout.height < 1 || layout.width > 20000 || layout.height > 20000) {
    throw InputError(path, "size", "must be 1..20000 pixels on each side");
  }
  layout.half_wall = readHalfWall(root, path, layout.resolution);
  const PixelFrame frame(layout.width, layout.height, layout.resolution);
  layout.rooms = readRooms(root["rooms"], path, frame, layout.half_wall);
  layout.doorways = readDoorways(root["doorways"], path, layout.rooms, frame, layout.half_wall);
  layout.obstacles = readObstacles(root["obstacles"], path, layout.rooms, frame);
  return layout;
}

DrawnWorld drawWorldLayout(const WorldLayout& layout) {
  DrawnWorld out{cv::Mat(layout.height, layout.width, CV_8U, cv::Scalar(0)),
                 cv::Mat(layout.height, layout.width, CV_8U, cv::Scalar(0))};
  for (const auto& room : layout.rooms) {
    out.map(cvRect(room.interior)).setTo(255);
    out.rooms(cvRect(room.interior)).setTo(room.label);
  }
  // Each half of the wall belongs to the room on its side of the shared edge.
  for (const auto& door : layout.doorways) {
    PixelRect first = door.opening;
    PixelRect second = door.opening;
    if (door.vertical_wall) {
      first.col1 = second.col0 = door.wall_line;
    } else {
      first.row1 = second.row0 = door.wall_line;
    }
    out.map(cvRect(door.opening)).setTo(255);
    out.rooms(cvRect(first)).setTo(door.room_a);
    out.rooms(cvRect(second)).setTo(door.room_b);
  }
  for (const auto& box : layout.obstacles) {
    out.map(cvRect(box)).setTo(0);
    out.rooms(cvRect(box)).setTo(0);
  }
  return out;
}

}  // namespace marblebot
