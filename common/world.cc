#include "common/world.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <sstream>

#include "common/clearance.h"
#include "common/input_error.h"
#include "common/marble_capacity.h"
#include "common/yaml_fields.h"

namespace marblebot {
namespace {

namespace fs = std::filesystem;

// Room for the robot at its start: marbles may not be spawned closer than this.
constexpr double kRobotStartKeepout = 0.6;  // m

// ---- Images ----

cv::Mat readGreyImage(const fs::path& image_path, const std::string& file,
                      const std::string& field) {
  if (!fs::exists(image_path)) {
    throw InputError(file, field, "image '" + image_path.string() + "' does not exist");
  }
  const cv::Mat raw = cv::imread(image_path.string(), cv::IMREAD_UNCHANGED);
  if (raw.empty()) {
    throw InputError(file, field, "cannot read image '" + image_path.string() + "'");
  }
  cv::Mat eight_bit;
  if (raw.depth() == CV_16U) {
    raw.convertTo(eight_bit, CV_8U, 1.0 / 257.0);
  } else if (raw.depth() == CV_8U) {
    eight_bit = raw;
  } else {
    throw InputError(file, field, "unsupported pixel depth in '" + image_path.string() + "'");
  }
  // Grey level = mean of the colour channels; alpha is ignored (map_server does the same).
  cv::Mat grey;
  switch (eight_bit.channels()) {
    case 1:
      grey = eight_bit;
      break;
    case 2:
      cv::extractChannel(eight_bit, grey, 0);
      break;
    case 3:
    case 4: {
      std::vector<cv::Mat> planes;
      cv::split(eight_bit, planes);
      cv::Mat sum;
      planes[0].convertTo(sum, CV_32F);
      cv::accumulate(planes[1], sum);
      cv::accumulate(planes[2], sum);
      sum.convertTo(grey, CV_8U, 1.0 / 3.0);
      break;
    }
    default:
      throw InputError(file, field, "unsupported channel count in '" + image_path.string() + "'");
  }
  return grey;
}

struct Thresholds {
  double occupied = 0.65;
  double free = 0.196;
  bool negate = false;
};

GridMap gridFromImage(const cv::Mat& grey, double resolution, const Vec2& origin,
                      const Thresholds& t) {
  std::vector<Cell> cells(static_cast<std::size_t>(grey.cols) * grey.rows);
  for (int row = 0; row < grey.rows; ++row) {
    const auto* in = grey.ptr<std::uint8_t>(row);
    for (int col = 0; col < grey.cols; ++col) {
      const double value = t.negate ? in[col] : 255 - in[col];
      const double occupancy = value / 255.0;
      Cell cell = Cell::kUnknown;
      if (occupancy > t.occupied) cell = Cell::kOccupied;
      if (occupancy < t.free) cell = Cell::kFree;
      cells[static_cast<std::size_t>(row) * grey.cols + col] = cell;
    }
  }
  return GridMap(grey.cols, grey.rows, resolution, origin, std::move(cells));
}

RoomMap roomsFromImage(const cv::Mat& grey) {
  return RoomMap(grey.cols, grey.rows,
                 std::vector<std::uint8_t>(grey.begin<std::uint8_t>(), grey.end<std::uint8_t>()));
}

// ---- Sections of the YAML ----

MarbleSpec readMarbles(const YAML::Node& node, const std::string& file) {
  MarbleSpec spec;
  if (!node) return spec;
  if (!node.IsMap()) throw InputError(file, "marbles", "expected a mapping");
  rejectUnknownKeys(node, {"count", "radius", "colour", "spawn_weights"}, file, "marbles.");
  if (node["count"]) {
    spec.count = readInt(node["count"], file, "marbles.count");
    if (spec.count < 0) {
      throw InputError(file, "marbles.count", "must be >= 0, got " + std::to_string(spec.count));
    }
  }
  if (node["radius"]) {
    spec.radius = readNumber(node["radius"], file, "marbles.radius");
    if (!(spec.radius > 0.0)) throw InputError(file, "marbles.radius", "must be > 0");
  }
  if (node["colour"]) {
    const auto rgb = readNumbers(node["colour"], file, "marbles.colour", 3);
    for (std::size_t i = 0; i < 3; ++i) {
      if (rgb[i] < 0 || rgb[i] > 255) {
        throw InputError(file, "marbles.colour", "components must be in 0..255");
      }
      spec.colour[i] = static_cast<std::uint8_t>(rgb[i]);
    }
  }
  if (const auto weights = node["spawn_weights"]) {
    if (!weights.IsMap()) throw InputError(file, "marbles.spawn_weights", "expected a mapping");
    for (const auto& entry : weights) {
      const std::string key = "marbles.spawn_weights." + entry.first.Scalar();
      const int label = readInt(entry.first, file, key);
      const double weight = readNumber(entry.second, file, key);
      if (label < 1 || label > 255) throw InputError(file, key, "room label must be 1..255");
      if (weight < 0.0) throw InputError(file, key, "weight must be >= 0");
      spec.spawn_weights[label] = weight;
    }
  }
  return spec;
}

void validate(World& world, const std::string& file) {
  if (!world.grid.isFree(world.robot_start.position())) {
    throw InputError(file, "robot.start", "the start is not in free space");
  }
  if (world.marbles.count > 0) {
    const auto count = static_cast<std::size_t>(world.marbles.count);
    if (marbleCapacity(world.grid, marbleFit(world), count) < world.marbles.count) {
      const int capacity = marbleCapacity(world.grid, marbleFit(world));
      std::ostringstream radius;
      radius << world.marbles.radius;
      throw InputError(file, "marbles.count",
                       std::to_string(world.marbles.count) + " marbles of radius " + radius.str() +
                           " m do not fit in the free space (" + std::to_string(capacity) +
                           " fit)");
    }
  }
}

World loadYamlWorld(const std::string& path) {
  const YAML::Node root = parseYamlFile(path);
  const fs::path dir = fs::path(path).parent_path();
  // map_server's keys and our extensions (DESIGN.md "Worlds"); anything else is a typo.
  rejectUnknownKeys(root,
                    {"image", "resolution", "origin", "occupied_thresh", "free_thresh", "negate",
                     "mode", "rooms", "wall_height", "robot", "marbles"},
                    path, "");
  if (root["mode"] && root["mode"].Scalar() != "trinary") {
    throw InputError(path, "mode", "only map_server's trinary mode is supported");
  }

  if (!root["image"]) throw InputError(path, "image", "missing");
  const fs::path image = dir / readString(root["image"], path, "image");
  if (!root["resolution"]) throw InputError(path, "resolution", "missing");
  const double resolution = readNumber(root["resolution"], path, "resolution");
  if (!(resolution > 0.0)) throw InputError(path, "resolution", "must be > 0");
  if (!root["origin"]) throw InputError(path, "origin", "missing");
  const auto origin = readNumbers(root["origin"], path, "origin", 3);
  if (origin[2] != 0.0)
    throw InputError(path, "origin", "a rotated map (yaw != 0) is not supported");

  Thresholds t;
  if (root["occupied_thresh"])
    t.occupied = readNumber(root["occupied_thresh"], path, "occupied_thresh");
  if (root["free_thresh"]) t.free = readNumber(root["free_thresh"], path, "free_thresh");
  if (t.occupied < 0 || t.occupied > 1)
    throw InputError(path, "occupied_thresh", "must be in 0..1");
  if (t.free < 0 || t.free > t.occupied) {
    throw InputError(path, "free_thresh", "must be in 0..occupied_thresh");
  }
  if (root["negate"]) {
    const int negate = readInt(root["negate"], path, "negate");
    if (negate != 0 && negate != 1) throw InputError(path, "negate", "must be 0 or 1");
    t.negate = negate == 1;
  }

  World world;
  world.name = fs::path(path).stem().string();
  world.source = path;
  world.grid =
      gridFromImage(readGreyImage(image, path, "image"), resolution, Vec2{origin[0], origin[1]}, t);

  if (root["rooms"]) {
    const fs::path rooms = dir / readString(root["rooms"], path, "rooms");
    const cv::Mat labels = readGreyImage(rooms, path, "rooms");
    if (labels.cols != world.grid.width() || labels.rows != world.grid.height()) {
      throw InputError(path, "rooms",
                       "image is " + std::to_string(labels.cols) + "x" +
                           std::to_string(labels.rows) + ", the map is " +
                           std::to_string(world.grid.width()) + "x" +
                           std::to_string(world.grid.height()));
    }
    world.rooms = roomsFromImage(labels);
  }
  if (root["wall_height"]) {
    world.wall_height = readNumber(root["wall_height"], path, "wall_height");
    if (!(world.wall_height > 0.0)) throw InputError(path, "wall_height", "must be > 0");
  }
  if (const auto robot = root["robot"]) {
    if (!robot.IsMap()) throw InputError(path, "robot", "expected a mapping");
    rejectUnknownKeys(robot, {"start"}, path, "robot.");
    if (robot["start"]) {
      const auto start = readNumbers(robot["start"], path, "robot.start", 3);
      world.robot_start = {start[0], start[1], wrapAngle(start[2])};
    }
  }
  world.marbles = readMarbles(root["marbles"], path);
  for (const auto& [label, weight] : world.marbles.spawn_weights) {
    (void)weight;
    const auto& present = world.rooms.labels();
    if (std::find(present.begin(), present.end(), label) == present.end()) {
      throw InputError(path, "marbles.spawn_weights." + std::to_string(label),
                       "no room with this label in the rooms image");
    }
  }
  validate(world, path);
  return world;
}

bool hasYamlExtension(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  return ext == ".yaml" || ext == ".yml";
}

}  // namespace

RoomMap::RoomMap(int width, int height, std::vector<std::uint8_t> labels)
    : width_(width), height_(height), labels_(std::move(labels)) {
  std::set<int> present(labels_.begin(), labels_.end());
  present.erase(0);
  present_.assign(present.begin(), present.end());
}

int RoomMap::labelAt(Pixel p) const {
  if (labels_.empty() || p.col < 0 || p.row < 0 || p.col >= width_ || p.row >= height_) return 0;
  return labels_[static_cast<std::size_t>(p.row) * width_ + p.col];
}

MarbleFit marbleFit(const World& world) {
  MarbleFit fit;
  fit.radius = world.marbles.radius;
  fit.start = world.robot_start.position();
  fit.start_keepout = kRobotStartKeepout;
  return fit;
}

int World::roomAt(const Vec2& world) const { return rooms.labelAt(grid.worldToPixel(world)); }

std::vector<Room> World::roomSummary() const {
  std::map<int, Room> rooms_by_label;
  for (int label : rooms.labels()) rooms_by_label[label].label = label;
  const double cell_area = grid.resolution() * grid.resolution();
  for (int row = 0; row < grid.height(); ++row) {
    for (int col = 0; col < grid.width(); ++col) {
      const Pixel p{col, row};
      const int label = rooms.labelAt(p);
      if (label == 0 || grid.at(p) != Cell::kFree) continue;
      Room& room = rooms_by_label[label];
      room.area += cell_area;
      room.centroid += grid.pixelCentre(p) * cell_area;
    }
  }
  std::vector<Room> summary;
  for (auto& [label, room] : rooms_by_label) {
    if (room.area > 0) room.centroid /= room.area;
    summary.push_back(room);
  }
  return summary;
}

World loadFloorPlan(const std::string& image_path, double resolution, std::optional<Vec2> origin) {
  if (!(resolution > 0.0)) throw InputError(image_path, "resolution", "must be > 0");
  const cv::Mat grey = readGreyImage(image_path, image_path, "image");
  const Vec2 lower_left =
      origin.value_or(Vec2{-0.5 * grey.cols * resolution, -0.5 * grey.rows * resolution});
  World world;
  world.name = fs::path(image_path).stem().string();
  world.source = image_path;
  world.grid = gridFromImage(grey, resolution, lower_left, Thresholds{});
  validate(world, image_path);
  return world;
}

World loadWorld(const std::string& path) {
  if (hasYamlExtension(path)) return loadYamlWorld(path);
  return loadFloorPlan(path, kReferenceResolution);
}

}  // namespace marblebot
