#include "control/control_config.h"

#include <filesystem>

#include "common/config_file.h"
#include "common/data_path.h"
#include "common/input_error.h"

namespace marblebot::control {
namespace {

// A positive finite number at `key`, if present.
void positive(ConfigMap& section, const char* key, double* value) {
  double v = *value;
  section.read(key, &v);
  if (!(v > 0.0)) throw InputError(section.file(), section.field(key), "must be a positive number");
  *value = v;
}

}  // namespace

// Found beside the executable (common/data_path.h), never through a source-tree path
// compiled in; when it is nowhere, the bare name makes loading fail with a line naming it.
std::string defaultEnginePath() {
  return findDataFile("control/obstacle_goal.fll").value_or("control/obstacle_goal.fll");
}

ControlConfig defaultControlConfig() {
  ControlConfig c;
  c.controller.engine_path = defaultEnginePath();
  return c;
}

ControlConfig loadControlConfig(const std::string& path) {
  ControlConfig c = defaultControlConfig();
  ConfigMap root = ConfigMap::load(path);

  if (root.has("engine")) {
    std::filesystem::path p(root.text("engine"));
    if (p.is_relative()) p = std::filesystem::path(path).parent_path() / p;
    c.controller.engine_path = p.lexically_normal().string();
  }
  ConfigMap limits = root.section("limits");
  positive(limits, "max_linear", &c.controller.limits.max_linear);
  positive(limits, "max_angular", &c.controller.limits.max_angular);
  limits.finish();

  ConfigMap goal = root.section("goal");
  positive(goal, "max_age", &c.loop.goal_max_age);
  positive(goal, "default_tolerance", &c.controller.default_tolerance);
  positive(goal, "marble_radius", &c.controller.marble_radius);
  positive(goal, "marble_margin", &c.controller.scan.exclude_margin);
  goal.finish();

  ConfigMap scan = root.section("scan");
  positive(scan, "timeout", &c.loop.scan_timeout);
  positive(scan, "max_range", &c.controller.scan.max_range);
  positive(scan, "front_half_width", &c.controller.scan.front_half_width);
  positive(scan, "side_min_angle", &c.controller.scan.side_min_angle);
  positive(scan, "side_max_angle", &c.controller.scan.side_max_angle);
  scan.finish();
  if (c.controller.scan.side_min_angle >= c.controller.scan.side_max_angle) {
    throw InputError(path, "scan.side_max_angle", "must be larger than scan.side_min_angle");
  }
  ConfigMap pose = root.section("pose");
  positive(pose, "max_age", &c.loop.pose_max_age);
  pose.finish();

  ConfigMap channels = root.section("channels");
  channels.read("scan", &c.channels.scan);
  channels.read("pose", &c.channels.pose);
  channels.read("goal", &c.channels.goal);
  channels.read("drive", &c.channels.drive);
  channels.finish();
  root.finish();
  return c;
}

}  // namespace marblebot::control
