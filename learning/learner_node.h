// The marblebot-learner LCM node (the thin part): plans at start from the store, hands
// ROOM_PLAN to the mission, records the run's finds when its mission has ended.
#pragma once

#include <string>

#include "learning/mdp.h"
#include "learning/plan.h"

namespace marblebot::learning {

struct NodeOptions {
  std::string world;
  std::string store;  // "" = FindStore::defaultPath()
  std::string url;
  PlanOptions plan;
  MdpParams params{20.0, 1.2, 10.0, 0.9};  // one distance unit = 10 m (docs/learning.md)
  double prior_strength = 20.0;
  bool observe = false;        // record finds, publish no ROOM_PLAN
  bool segment = false;        // segment the map into rooms even when it has labels
  double planner_wait = 20.0;  // s of wall time to wait for the planner before heartbeats
};

int runLearnerNode(const NodeOptions& options);

}  // namespace marblebot::learning
