// A world's room graph as the learner's MDP: the rooms, their areas and adjacency with
// path lengths from planning's RoomGraph (the same graph the mission searches), exported
// by planning/room_export.h and read back, so a world and a graph file are one format.
// Rooms the start cannot reach are left out (the MDP has to visit every room).
#pragma once

#include <map>
#include <string>

#include "common/world.h"
#include "learning/mdp.h"
#include "planning/room_graph.h"

namespace marblebot::learning {

struct WorldGraph {
  RoomGraphSpec spec;            // p: each room's share of the floor (no finds yet)
  std::map<int, double> areas;   // label -> m², the rooms of spec
  std::vector<int> unreachable;  // rooms left out
};

// `params` replaces the export's MDP constants.
WorldGraph worldGraph(const World& world, const planning::RoomGraph& rooms,
                      const MdpParams& params);

}  // namespace marblebot::learning
