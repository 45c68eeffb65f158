#include "planning/room_export.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace marblebot::planning {
namespace {

std::string number(double value, int decimals) {
  if (!std::isfinite(value)) return "inf";
  std::ostringstream out;
  out << std::fixed << std::setprecision(decimals) << value;
  return out.str();
}

nlohmann::json point(const Vec2& p) { return nlohmann::json::array({p.x(), p.y()}); }

nlohmann::json finiteOrNull(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

}  // namespace

std::string roomsCsv(const RoomGraph& graph) {
  std::ostringstream out;
  out << "label,area_m2,cells,interior_x,interior_y,clearance_m,centroid_x,centroid_y\n";
  for (const auto& r : graph.rooms()) {
    out << r.label << ',' << number(r.area, 3) << ',' << r.cells << ',' << number(r.interior.x(), 3)
        << ',' << number(r.interior.y(), 3) << ',' << number(r.clearance, 3) << ','
        << number(r.centroid.x(), 3) << ',' << number(r.centroid.y(), 3) << '\n';
  }
  return out.str();
}

std::string pathLengthsCsv(const RoomGraph& graph) {
  std::ostringstream out;
  out << "room";
  for (const auto& r : graph.rooms()) out << ',' << r.label;
  out << '\n';
  const auto& m = graph.pathLengths();
  for (std::size_t i = 0; i < m.size(); ++i) {
    out << graph.rooms()[i].label;
    for (double d : m[i]) out << ',' << number(d, 3);
    out << '\n';
  }
  return out.str();
}

nlohmann::json roomGraphJson(const RoomGraph& graph, const Vec2& start,
                             const LearnerDefaults& learner) {
  double total_area = 0.0;
  for (const auto& r : graph.rooms()) total_area += r.area;
  nlohmann::json p = nlohmann::json::object(), rooms = nlohmann::json::array();
  nlohmann::json adjacency = nlohmann::json::object(), labels = nlohmann::json::array();
  for (const auto& r : graph.rooms()) {
    const std::string key = std::to_string(r.label);
    p[key] = total_area > 0.0 ? r.area / total_area : 0.0;
    rooms.push_back({{"label", r.label},
                     {"area", r.area},
                     {"cells", r.cells},
                     {"interior", point(r.interior)},
                     {"clearance", r.clearance},
                     {"centroid", point(r.centroid)}});
    adjacency[key] = graph.neighbours(r.label);
    labels.push_back(r.label);
  }
  nlohmann::json doorways = nlohmann::json::array(), edges = nlohmann::json::array();
  for (const auto& d : graph.doorways()) {
    doorways.push_back(
        {{"rooms", {d.room_a, d.room_b}}, {"position", point(d.position)}, {"width", d.width}});
  }
  for (const auto& r : graph.rooms()) {
    for (int other : graph.neighbours(r.label)) {
      const double length = graph.pathLength(r.label, other);
      if (other > r.label && std::isfinite(length)) edges.push_back({r.label, other, length});
    }
  }
  nlohmann::json matrix = nlohmann::json::array();
  for (const auto& row : graph.pathLengths()) {
    nlohmann::json out_row = nlohmann::json::array();
    for (double d : row) out_row.push_back(finiteOrNull(d));
    matrix.push_back(out_row);
  }
  return {{"start", startRoom(graph, start)},
          {"p", p},
          {"edges", edges},
          {"reward_scale", learner.reward_scale},
          {"dist_factor", learner.dist_factor},
          {"dist_unit", learner.dist_unit},
          {"gamma", learner.gamma},
          {"source", graph.source() == RoomSource::kLabelImage ? "labels" : "segmentation"},
          {"robot_radius", graph.robotRadius()},
          {"resolution", graph.grid().resolution()},
          {"rooms", rooms},
          {"doorways", doorways},
          {"adjacency", adjacency},
          {"distances", {{"labels", labels}, {"matrix", matrix}}}};
}

}  // namespace marblebot::planning
