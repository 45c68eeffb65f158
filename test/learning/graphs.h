// Room graphs for the learning tests: the hand-solved triangle and the seed's examples.
#pragma once

#include <string>

#include "learning/graph_file.h"
#include "learning/mdp.h"

namespace marblebot::learning::testing {

// Three rooms, all adjacent: 1-2 length 1, 1-3 length 4, 2-3 length 2; start 1; entry
// rewards 2: 10, 3: 20 (p 0.1, 0.25, 0.5, scale 20); dist_factor 1, unit 1, γ 0.9.
// By hand: 1→2 (10 − 1 = 9) then 2→3 (20 − 2 = 18): 9 + 0.9·18 = 25.2;
//          1→3 (20 − 4 = 16) then 3→2 (10 − 2 = 8):  16 + 0.9·8 = 23.2.
inline RoomGraphSpec triangle() {
  RoomGraphSpec spec;
  spec.start = 1;
  spec.labels = {1, 2, 3};
  spec.p = {0.1, 0.25, 0.5};
  spec.edges = {{1, 2, 1.0}, {1, 3, 4.0}, {2, 3, 2.0}};
  spec.params = {20.0, 1.0, 1.0, 0.9};
  return spec;
}

inline std::string example(const std::string& name) {
  return std::string(MARBLEBOT_SOURCE_DIR) + "/learning/examples/" + name;
}

}  // namespace marblebot::learning::testing
