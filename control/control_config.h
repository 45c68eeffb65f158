// marblebot-control's parameters: the controller's (engine file, limits, feature
// geometry), the timing rules, and the channel names. Read from YAML; every field is
// optional and a bad one is an InputError naming the file and the field.
#pragma once

#include <string>

#include "control/control_loop.h"
#include "control/controller.h"

namespace marblebot::control {

struct Channels {
  std::string scan = "SCAN";
  std::string pose = "POSE_TRUTH";
  std::string goal = "GOAL";
  std::string drive = "DRIVE";
};

struct ControlConfig {
  ControllerConfig controller;
  LoopConfig loop;
  Channels channels;
};

// The shipped engine, control/obstacle_goal.fll, found by the data-file rule of
// common/data_path.h (beside the executable or under its install prefix).
std::string defaultEnginePath();

// Defaults, then the YAML file's fields over them. A relative `engine` is resolved
// against the YAML file's folder.
ControlConfig defaultControlConfig();
ControlConfig loadControlConfig(const std::string& path);

}  // namespace marblebot::control
