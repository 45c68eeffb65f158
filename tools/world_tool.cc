// marblebot-world: loads a world, prints what it holds, and draws it to a PNG.
// The quick way to check a world file, and the source of the world pictures in docs/.
// --info adds what the stack will make of it (issue 10): its cells, the simulator's static
// collision (the grid collider, and how many boxes the whole map would merge into), its
// rooms (labelled, or as the planner segments them) and how many marbles fit.
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "common/cli.h"
#include "common/input_error.h"
#include "common/world.h"
#include "common/world_picture.h"
#include "planning/room_graph.h"
#include "planning/segmentation.h"
#include "sim/wall_boxes.h"

namespace {

using marblebot::World;

nlohmann::json describe(const World& world) {
  nlohmann::json rooms = nlohmann::json::array();
  for (const auto& room : world.roomSummary()) {
    rooms.push_back({{"label", room.label},
                     {"area_m2", room.area},
                     {"centroid", {room.centroid.x(), room.centroid.y()}}});
  }
  const auto& g = world.grid;
  const double cell_area = g.resolution() * g.resolution();
  return {{"world", world.name},
          {"source", world.source},
          {"pixels", {g.width(), g.height()}},
          {"resolution", g.resolution()},
          {"size_m", {g.widthMetres(), g.heightMetres()}},
          {"origin", {g.origin().x(), g.origin().y()}},
          {"free_area_m2", g.countCells(marblebot::Cell::kFree) * cell_area},
          {"wall_height", world.wall_height},
          {"robot_start", {world.robot_start.x, world.robot_start.y, world.robot_start.theta}},
          {"marbles", {{"count", world.marbles.count}, {"radius", world.marbles.radius}}},
          {"rooms", rooms}};
}

// The --info figures: each a few tenths of a second on a 1,000 x 1,000-cell map.
nlohmann::json info(const World& world) {
  const auto& g = world.grid;
  nlohmann::json rooms;
  if (!world.rooms.empty()) {
    rooms = {{"source", "labels"}, {"count", world.rooms.labels().size()}};
  } else {
    // What marblebot-planner and marblebot-rooms do with an unlabelled map.
    const marblebot::GridMap working =
        marblebot::planning::workingGrid(g, marblebot::planning::RoomGraphOptions{}.max_resolution);
    const auto seg = marblebot::planning::segmentRooms(working);
    rooms = {{"source", "segmentation"}, {"count", seg.rooms}, {"threshold_m", seg.threshold}};
  }
  return {{"cells",
           {{"total", static_cast<long>(g.width()) * g.height()},
            {"free", g.countCells(marblebot::Cell::kFree)},
            {"occupied", g.countCells(marblebot::Cell::kOccupied)},
            {"unknown", g.countCells(marblebot::Cell::kUnknown)}}},
          {"static_collision",
           {{"grid_collider_geoms", 1},
            {"merged_wall_boxes", marblebot::sim::mergeWallCells(g).size() + 4}}},
          {"rooms", rooms},
          {"marbles_fit", marblebot::marbleCapacity(g, marblebot::marbleFit(world))}};
}

void printInfo(const nlohmann::json& i) {
  const auto& c = i["cells"];
  std::cout << "cells       " << c["total"] << ": " << c["free"] << " free, " << c["occupied"]
            << " occupied, " << c["unknown"] << " unknown\n"
            << "collision   grid collider, 1 geom (the walls merged into boxes: "
            << i["static_collision"]["merged_wall_boxes"] << ", 4 of them at the border)\n";
  const auto& r = i["rooms"];
  if (r["source"] == "labels") {
    std::cout << "rooms       " << r["count"] << " labelled\n";
  } else {
    std::cout << "rooms       none labelled; segmented: " << r["count"] << " (threshold "
              << r["threshold_m"].get<double>() << " m)\n";
  }
  std::cout << "marbles fit " << i["marbles_fit"] << " of the world's radius\n";
}

void printTable(const nlohmann::json& d) {
  std::cout << std::fixed << std::setprecision(2);
  std::cout << "world       " << d["world"].get<std::string>() << "  ("
            << d["source"].get<std::string>() << ")\n"
            << "grid        " << d["pixels"][0] << " x " << d["pixels"][1] << " px at "
            << std::setprecision(4) << d["resolution"].get<double>() << std::setprecision(2)
            << " m/px = " << d["size_m"][0].get<double>() << " x " << d["size_m"][1].get<double>()
            << " m\n"
            << "free area   " << d["free_area_m2"].get<double>() << " m2\n"
            << "marbles     " << d["marbles"]["count"] << " of radius "
            << d["marbles"]["radius"].get<double>() << " m\n"
            << "rooms       " << d["rooms"].size() << "\n";
  for (const auto& room : d["rooms"]) {
    std::cout << "  room " << std::setw(3) << room["label"].get<int>() << "  " << std::setw(8)
              << room["area_m2"].get<double>() << " m2  centroid ("
              << room["centroid"][0].get<double>() << ", " << room["centroid"][1].get<double>()
              << ")\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Load a world (map_server YAML or bare floor-plan image), describe it, draw it."};
  std::string path, picture;
  double resolution = marblebot::kReferenceResolution;
  bool json = false, with_info = false;
  app.add_option("world", path, "world YAML, or a floor-plan PNG")->required();
  app.add_option("--picture", picture, "write a PNG picture of the world here");
  app.add_option("--resolution", resolution, "m/px for a bare floor-plan image")
      ->capture_default_str();
  app.add_flag("--json", json, "print one JSON object instead of a table");
  app.add_flag("--info", with_info,
               "also: cells, static collision (grid collider / merged wall boxes), rooms "
               "(labelled or segmented as the planner does), how many marbles fit");
  return marblebot::runMain("marblebot-world", app, argc, argv, [&] {
    const bool yaml = path.ends_with(".yaml") || path.ends_with(".yml");
    const World world =
        yaml ? marblebot::loadWorld(path) : marblebot::loadFloorPlan(path, resolution);
    auto d = describe(world);
    if (with_info) d["info"] = info(world);
    if (json) {
      std::cout << d.dump() << '\n';
    } else {
      printTable(d);
      if (with_info) printInfo(d["info"]);
    }
    if (!picture.empty()) {
      if (!cv::imwrite(picture, marblebot::drawWorld(world))) {
        throw std::runtime_error("cannot write picture '" + picture + "'");
      }
      std::cerr << "marblebot-world: picture written to " << picture << '\n';
    }
    return marblebot::kExitOk;
  });
}
