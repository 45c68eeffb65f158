#include "learning/world_graph.h"

#include <set>

#include "learning/graph_file.h"
#include "planning/room_export.h"

namespace marblebot::learning {

WorldGraph worldGraph(const World& world, const planning::RoomGraph& rooms,
                      const MdpParams& params) {
  nlohmann::json j = planning::roomGraphJson(rooms, Vec2(world.robot_start.x, world.robot_start.y));
  const int start = j["start"].get<int>();
  // Keep the rooms the start reaches through the edges.
  std::map<int, std::vector<int>> adj;
  for (const auto& e : j["edges"])
    adj[e[0].get<int>()].push_back(e[1].get<int>()),
        adj[e[1].get<int>()].push_back(e[0].get<int>());
  std::set<int> reached{start};
  std::vector<int> stack{start};
  while (!stack.empty()) {
    const int r = stack.back();
    stack.pop_back();
    for (int to : adj[r]) {
      if (reached.insert(to).second) stack.push_back(to);
    }
  }
  WorldGraph out;
  nlohmann::json p = nlohmann::json::object();
  for (const auto& [key, value] : j["p"].items()) {
    if (reached.count(std::stoi(key))) {
      p[key] = value;
    } else {
      out.unreachable.push_back(std::stoi(key));
    }
  }
  nlohmann::json edges = nlohmann::json::array();
  for (const auto& e : j["edges"]) {
    if (reached.count(e[0].get<int>())) edges.push_back(e);
  }
  j["p"] = p;
  j["edges"] = edges;
  j["reward_scale"] = params.reward_scale;
  j["dist_factor"] = params.dist_factor;
  j["dist_unit"] = params.dist_unit;
  j["gamma"] = params.gamma;
  out.spec = parseRoomGraph(j, world.source);
  for (const auto& r : rooms.rooms()) {
    if (reached.count(r.label)) out.areas[r.label] = r.area;
  }
  return out;
}

}  // namespace marblebot::learning
