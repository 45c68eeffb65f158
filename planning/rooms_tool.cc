// marblebot-rooms: a world's room graph (from its label image, or segmented), its
// segmentation score against the label image, CSV / JSON export and a picture.
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/cli.h"
#include "common/input_error.h"
#include "common/world.h"
#include "planning/room_export.h"
#include "planning/room_graph.h"
#include "planning/room_picture.h"
#include "planning/segmentation.h"

namespace {

using namespace marblebot;
using namespace marblebot::planning;

struct Options {
  std::string world, csv, json, picture;
  double resolution = kReferenceResolution;
  bool segment = false, score = false;
  RoomGraphOptions graph;
};

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

// The world's label image on the working grid (upsampled as the grid is).
cv::Mat truthOn(const World& world, const GridMap& working) {
  cv::Mat labels(world.grid.height(), world.grid.width(), CV_8U);
  std::copy(world.rooms.data().begin(), world.rooms.data().end(), labels.ptr<std::uint8_t>(0));
  if (working.width() != labels.cols) {
    cv::resize(labels, labels, cv::Size(working.width(), working.height()), 0, 0,
               cv::INTER_NEAREST);
  }
  return labels;
}

void printScore(const SegmentationScore& s) {
  std::cout << std::fixed << std::setprecision(1) << "score       " << s.segments
            << " segments for " << s.true_rooms << " rooms: recall " << 100.0 * s.mean_recall
            << " %, precision " << 100.0 * s.mean_precision << " % (Bormann, per room)\n";
  for (const auto& e : s.recall) {
    std::cout << "  room    " << std::setw(3) << e.label << "  recall    " << std::setw(5)
              << 100.0 * e.value << " %  (segment " << e.best_match << ")\n";
  }
  for (const auto& e : s.precision) {
    std::cout << "  segment " << std::setw(3) << e.label << "  precision " << std::setw(5)
              << 100.0 * e.value << " %  (room " << e.best_match << ")\n";
  }
}

void printGraph(const World& world, const RoomGraph& g, const Segmentation* seg) {
  std::cout << std::fixed << std::setprecision(2) << "world       " << world.name << "  ("
            << world.source << ")\n"
            << "grid        " << g.grid().width() << " x " << g.grid().height() << " px at "
            << std::setprecision(4) << g.grid().resolution() << std::setprecision(2)
            << " m/px, robot radius " << g.robotRadius() << " m\n"
            << "rooms       " << g.rooms().size() << " from ";
  if (seg) {
    std::cout << "segmentation (threshold " << seg->threshold << " m, " << seg->seeds
              << " seeds)\n";
  } else {
    std::cout << "the label image\n";
  }
  for (const auto& r : g.rooms()) {
    std::cout << "  room " << std::setw(3) << r.label << "  " << std::setw(8) << r.area
              << " m2  interior (" << r.interior.x() << ", " << r.interior.y() << ") clear "
              << r.clearance << " m  neighbours";
    for (int n : g.neighbours(r.label)) std::cout << ' ' << n;
    std::cout << '\n';
  }
  std::cout << "doorways    " << g.doorways().size() << '\n';
  for (const auto& d : g.doorways()) {
    std::cout << "  " << std::setw(3) << d.room_a << " - " << std::setw(3) << d.room_b << "  at ("
              << d.position.x() << ", " << d.position.y() << ")  width " << d.width << " m\n";
  }
  std::cout << "path lengths (m), shortest free path between interior points:\n"
            << pathLengthsCsv(g);
}

int run(Options& o) {
  const bool yaml = o.world.ends_with(".yaml") || o.world.ends_with(".yml");
  const World world = yaml ? loadWorld(o.world) : loadFloorPlan(o.world, o.resolution);
  if (world.grid.countCells(Cell::kFree) == 0) {
    throw InputError(world.source, "image", "the map has no free cell");
  }
  const bool segment = o.segment || world.rooms.empty();
  if (o.score && world.rooms.empty()) {
    throw InputError(world.source, "rooms", "no room label image to score against");
  }
  const GridMap working = workingGrid(world.grid, o.graph.max_resolution);
  Segmentation seg;
  if (segment || o.score) seg = segmentRooms(working, o.graph.segmentation);
  RoomGraphOptions as_is = o.graph;
  as_is.max_resolution = 0.0;  // already on the working grid
  const RoomGraph graph =
      segment ? buildRoomGraph(working, seg.labels, RoomSource::kSegmentation, as_is)
              : buildRoomGraph(world, o.graph);
  printGraph(world, graph, segment ? &seg : nullptr);
  if (o.score) printScore(scoreSegmentation(seg.labels, truthOn(world, working)));
  if (!o.csv.empty()) {
    writeFile(o.csv, pathLengthsCsv(graph));
    const std::filesystem::path rooms_csv =
        std::filesystem::path(o.csv).replace_extension().string() + "_rooms.csv";
    writeFile(rooms_csv.string(), roomsCsv(graph));
    std::cerr << "marblebot-rooms: CSV written to " << o.csv << " and " << rooms_csv.string()
              << '\n';
  }
  if (!o.json.empty()) {
    writeFile(o.json, roomGraphJson(graph, world.robot_start.position()).dump(2) + "\n");
    std::cerr << "marblebot-rooms: JSON written to " << o.json << '\n';
  }
  if (!o.picture.empty()) {
    const std::string title = world.name + ": " + std::to_string(graph.rooms().size()) +
                              " rooms (" + (segment ? "segmented" : "label image") + ")";
    if (!cv::imwrite(o.picture, drawRoomGraph(graph, 1200, title))) {
      throw std::runtime_error("cannot write picture '" + o.picture + "'");
    }
    std::cerr << "marblebot-rooms: picture written to " << o.picture << '\n';
  }
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "A world's rooms as a graph: rooms, doorways, adjacency and room-to-room path lengths, "
      "from its room label image or by automatic segmentation (Bormann et al. 2016, distance "
      "transform). Exit 0 ok, 1 failure, 2 bad usage or input."};
  Options o;
  app.add_option("world", o.world, "world YAML, or a bare floor-plan PNG")->required();
  app.add_flag("--segment", o.segment,
               "segment the occupancy map even when the world has a label image");
  app.add_flag("--score", o.score,
               "segment and print Bormann's per-room recall and precision against the "
               "world's label image");
  app.add_option("--csv", o.csv,
                 "write the path-length matrix to this CSV, and the rooms to <stem>_rooms.csv");
  app.add_option("--json", o.json, "write the room graph as JSON (the learner's graph format)");
  app.add_option("--picture", o.picture, "write a PNG picture of the rooms and doorways");
  app.add_option("--resolution", o.resolution, "m/px for a bare floor-plan image")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--robot-radius", o.graph.robot_radius, "m, for the path lengths")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  auto& seg = o.graph.segmentation;
  app.add_option("--min-threshold", seg.min_threshold, "m, segmentation sweep start")
      ->capture_default_str();
  app.add_option("--max-threshold", seg.max_threshold, "m, segmentation sweep end")
      ->capture_default_str();
  app.add_option("--min-seed-area", seg.min_seed_area, "m2, smallest seed that is a room")
      ->capture_default_str();
  app.add_option("--max-seed-area", seg.max_seed_area, "m2, largest seed that is a room")
      ->capture_default_str();
  app.add_option("--min-room-area", seg.min_room_area, "m2, smaller rooms are merged")
      ->capture_default_str();
  app.add_option("--max-furniture-area", seg.max_furniture_area,
                 "m2, free-standing obstacles up to this are ignored by the segmentation")
      ->capture_default_str();
  return runMain("marblebot-rooms", app, argc, argv, [&] { return run(o); });
}
