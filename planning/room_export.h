// A room graph written out: CSV for tables and plots, JSON for the learner
// (issue 9: `marblebot-learner solve --graph G.json`).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "planning/room_graph.h"

namespace marblebot::planning {

// The learner's MDP constants written into the JSON (the seed's defaults; one distance
// unit is 10 m, about the seed's drawing unit). The learner may override them.
struct LearnerDefaults {
  double reward_scale = 20.0;
  double dist_factor = 1.2;
  double dist_unit = 10.0;  // m
  double gamma = 0.9;
};

// rooms.csv: label,area_m2,cells,interior_x,interior_y,clearance_m,centroid_x,centroid_y
std::string roomsCsv(const RoomGraph& graph);
// The path-length matrix: a header row "room,<label>,<label>,..." then one row per room;
// unreachable pairs are "inf".
std::string pathLengthsCsv(const RoomGraph& graph);

// One JSON object, the learner's graph format plus the room graph:
//   start      the room of `start` (startRoom)
//   p          {"label": share}: the room's share of the total free area (marbles
//              uniform over the floor: the map knows nothing of where they are)
//   edges      [[a, b, path length m], ...] for adjacent rooms, a < b, reachable only
//   reward_scale, dist_factor, dist_unit, gamma   (LearnerDefaults)
//   source     "labels" | "segmentation";  robot_radius, resolution (m)
//   rooms      [{label, area, cells, interior: [x, y], clearance, centroid: [x, y]}]
//   doorways   [{rooms: [a, b], position: [x, y], width}]
//   adjacency  {"label": [neighbour labels]}
//   distances  {labels: [...], matrix: [[m or null (unreachable)]]}
nlohmann::json roomGraphJson(const RoomGraph& graph, const Vec2& start,
                             const LearnerDefaults& learner = {});

}  // namespace marblebot::planning
