// The room graph file of `marblebot-learner solve --graph G.json` (issue 9), as
// planning/room_export.h writes it:
//   {"start": 3, "p": {"1": 0.012, ...}, "edges": [[1, 2, 2.78], ...],
//    "reward_scale": 20, "dist_factor": 1.2, "dist_unit": 1.0, "gamma": 0.9}
// Room labels are strings in `p`; edges are undirected with their distance. The MDP
// constants are optional (MdpParams' defaults). The room graph keys the export adds
// (source, rooms, doorways, adjacency, distances, ...) are accepted and ignored; any
// other key is an error, as everywhere in the project.
//
// Refused, with InputError(file, field, ...) (one line, exit 2): a file that is not JSON;
// a missing or empty `p`; a probability that is negative, not a number, or every one 0;
// an edge that is not [a, b, d], names a room without a probability, joins a room to
// itself, repeats another, or has a negative or non-finite distance; a start room without
// a probability; a room not connected to the start; gamma outside [0, 1), a dist_unit
// that is not positive, a negative reward_scale or dist_factor.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "learning/mdp.h"

namespace marblebot::learning {

// `source` names the file in errors.
RoomGraphSpec parseRoomGraph(const nlohmann::json& json, const std::string& source);
RoomGraphSpec readRoomGraph(const std::string& path);

// The spec as the same JSON (probabilities as given).
nlohmann::json roomGraphToJson(const RoomGraphSpec& spec);

}  // namespace marblebot::learning
