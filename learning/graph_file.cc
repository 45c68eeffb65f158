#include "learning/graph_file.h"

#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include "common/input_error.h"

namespace marblebot::learning {
namespace {

const std::set<std::string> kIgnoredKeys = {"source",   "robot_radius", "resolution", "rooms",
                                            "doorways", "adjacency",    "distances",  "comment"};

double number(const nlohmann::json& j, const std::string& source, const std::string& field) {
  if (!j.is_number()) throw InputError(source, field, "not a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw InputError(source, field, "not finite");
  return v;
}

int label(const nlohmann::json& j, const std::string& source, const std::string& field) {
  if (!j.is_number_integer()) throw InputError(source, field, "not a whole room label");
  return j.get<int>();
}

int labelKey(const std::string& key, const std::string& source) {
  std::size_t used = 0;
  int value = 0;
  try {
    value = std::stoi(key, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != key.size()) throw InputError(source, "p." + key, "not a room label");
  return value;
}

}  // namespace

RoomGraphSpec parseRoomGraph(const nlohmann::json& json, const std::string& source) {
  if (!json.is_object()) throw InputError(source, "", "not a JSON object");
  for (const auto& [key, value] : json.items()) {
    static const std::set<std::string> known = {"start",       "p",         "edges", "reward_scale",
                                                "dist_factor", "dist_unit", "gamma"};
    if (!known.count(key) && !kIgnoredKeys.count(key)) throw InputError(source, key, "unknown key");
  }
  RoomGraphSpec spec;
  // Probabilities.
  if (!json.contains("p")) throw InputError(source, "p", "missing");
  const auto& p = json["p"];
  if (!p.is_object()) throw InputError(source, "p", "not an object of room: probability");
  if (p.empty()) throw InputError(source, "p", "empty: no rooms");
  std::map<int, double> probability;
  for (const auto& [key, value] : p.items()) {
    const int room = labelKey(key, source);
    const double v = number(value, source, "p." + key);
    if (v < 0.0) throw InputError(source, "p." + key, "negative probability " + std::to_string(v));
    if (!probability.emplace(room, v).second) throw InputError(source, "p." + key, "repeated room");
  }
  double pmax = 0.0;
  for (const auto& [room, v] : probability) {
    spec.labels.push_back(room);
    spec.p.push_back(v);
    pmax = std::max(pmax, v);
  }
  if (!(pmax > 0.0)) throw InputError(source, "p", "every probability is 0");
  // Start.
  if (!json.contains("start")) throw InputError(source, "start", "missing");
  spec.start = label(json["start"], source, "start");
  if (!probability.count(spec.start)) {
    throw InputError(source, "start",
                     "room " + std::to_string(spec.start) + " has no probability in p");
  }
  // Edges.
  if (!json.contains("edges")) throw InputError(source, "edges", "missing");
  const auto& edges = json["edges"];
  if (!edges.is_array()) throw InputError(source, "edges", "not a list of [a, b, distance]");
  std::set<std::pair<int, int>> seen;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const std::string field = "edges[" + std::to_string(i) + "]";
    const auto& e = edges[i];
    if (!e.is_array() || e.size() != 3) throw InputError(source, field, "not [a, b, distance]");
    GraphEdge edge{label(e[0], source, field + "[0]"), label(e[1], source, field + "[1]"),
                   number(e[2], source, field + "[2]")};
    for (int room : {edge.a, edge.b}) {
      if (!probability.count(room)) {
        throw InputError(source, field,
                         "unknown room " + std::to_string(room) + " (no probability in p)");
      }
    }
    if (edge.a == edge.b)
      throw InputError(source, field, "joins room " + std::to_string(edge.a) + " to itself");
    if (edge.length < 0.0) {
      throw InputError(source, field + "[2]", "negative distance " + std::to_string(edge.length));
    }
    if (!seen.insert({std::min(edge.a, edge.b), std::max(edge.a, edge.b)}).second) {
      throw InputError(source, field,
                       "repeats the edge " + std::to_string(edge.a) + "-" + std::to_string(edge.b));
    }
    spec.edges.push_back(edge);
  }
  // Constants.
  auto constant = [&](const char* key, double& into) {
    if (json.contains(key)) into = number(json[key], source, key);
  };
  constant("reward_scale", spec.params.reward_scale);
  constant("dist_factor", spec.params.dist_factor);
  constant("dist_unit", spec.params.dist_unit);
  constant("gamma", spec.params.gamma);
  if (spec.params.reward_scale < 0.0) throw InputError(source, "reward_scale", "negative");
  if (spec.params.dist_factor < 0.0) throw InputError(source, "dist_factor", "negative");
  if (!(spec.params.dist_unit > 0.0)) throw InputError(source, "dist_unit", "not positive");
  if (!(spec.params.gamma >= 0.0 && spec.params.gamma < 1.0))
    throw InputError(source, "gamma", "not in [0, 1)");
  // Connected: every room reachable from the start.
  std::map<int, std::vector<int>> adj;
  for (const auto& e : spec.edges) adj[e.a].push_back(e.b), adj[e.b].push_back(e.a);
  std::set<int> reached{spec.start};
  std::vector<int> stack{spec.start};
  while (!stack.empty()) {
    const int r = stack.back();
    stack.pop_back();
    for (int to : adj[r]) {
      if (reached.insert(to).second) stack.push_back(to);
    }
  }
  for (int room : spec.labels) {
    if (!reached.count(room)) {
      throw InputError(source, "edges",
                       "disconnected: room " + std::to_string(room) +
                           " cannot be reached from the start room " + std::to_string(spec.start));
    }
  }
  return spec;
}

RoomGraphSpec readRoomGraph(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot read the file");
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path, "", std::string("not JSON (byte ") + std::to_string(e.byte) + ")");
  } catch (const nlohmann::json::exception&) {  // out_of_range 406: a number beyond a double
    throw InputError(path, "", "not JSON (a number out of range)");
  }
  return parseRoomGraph(json, path);
}

nlohmann::json roomGraphToJson(const RoomGraphSpec& spec) {
  nlohmann::json p = nlohmann::json::object(), edges = nlohmann::json::array();
  for (std::size_t i = 0; i < spec.labels.size(); ++i)
    p[std::to_string(spec.labels[i])] = spec.p[i];
  for (const auto& e : spec.edges) edges.push_back({e.a, e.b, e.length});
  return {{"start", spec.start},
          {"p", p},
          {"edges", edges},
          {"reward_scale", spec.params.reward_scale},
          {"dist_factor", spec.params.dist_factor},
          {"dist_unit", spec.params.dist_unit},
          {"gamma", spec.params.gamma}};
}

}  // namespace marblebot::learning
