// Following a deterministic policy on the dense MDP (visited sets as bit masks) from the
// start, with loop detection: a policy that revisits a state loops forever, and its return
// is the exact value of that endless cycle (so a greedy policy that never finishes is
// scored, not hung on).
#pragma once

#include <cstdint>
#include <functional>

#include "learning/mdp.h"

namespace marblebot::learning {

// choose(room, visited mask) -> action index k in [0, degree(room)).
using DenseChooser = std::function<int(int, std::uint32_t)>;

Rollout rolloutDense(const RoomMdp& mdp, const DenseChooser& choose);

}  // namespace marblebot::learning
