#include "control/control_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>

#include "common/input_error.h"

namespace marblebot::control {
namespace {

struct Reader {
  const std::string& file;

  // A positive finite number at node[key], if present.
  void positive(const YAML::Node& parent, const std::string& section, const char* key,
                double& value) const {
    const YAML::Node node = parent[key];
    if (!node) return;
    const std::string field = section + "." + key;
    double v = 0.0;
    try {
      v = node.as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(file, field, "expected a number");
    }
    if (!std::isfinite(v) || v <= 0.0) throw InputError(file, field, "must be a positive number");
    value = v;
  }
  void text(const YAML::Node& parent, const std::string& section, const char* key,
            std::string& value) const {
    const YAML::Node node = parent[key];
    if (!node) return;
    if (!node.IsScalar() || node.Scalar().empty()) {
      throw InputError(file, section + "." + key, "expected a non-empty string");
    }
    value = node.Scalar();
  }
  YAML::Node section(const YAML::Node& root, const char* key) const {
    const YAML::Node node = root[key];
    if (node && !node.IsMap()) throw InputError(file, key, "expected a mapping");
    return node ? node : YAML::Node(YAML::NodeType::Map);
  }
};

}  // namespace

std::string defaultEnginePath() {
  return std::string(MARBLEBOT_CONTROL_DIR) + "/obstacle_goal.fll";
}

ControlConfig defaultControlConfig() {
  ControlConfig c;
  c.controller.engine_path = defaultEnginePath();
  return c;
}

ControlConfig loadControlConfig(const std::string& path) {
  ControlConfig c = defaultControlConfig();
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path, "", "cannot read the file");
  } catch (const YAML::Exception& e) {
    throw InputError(path, "", std::string("not valid YAML: ") + e.what());
  }
  if (root.IsNull()) return c;
  if (!root.IsMap()) throw InputError(path, "", "expected a mapping at the top level");
  const Reader r{path};

  if (root["engine"]) {
    std::string engine;
    r.text(root, "", "engine", engine);
    std::filesystem::path p(engine);
    if (p.is_relative()) p = std::filesystem::path(path).parent_path() / p;
    c.controller.engine_path = p.lexically_normal().string();
  }
  const YAML::Node limits = r.section(root, "limits");
  r.positive(limits, "limits", "max_linear", c.controller.limits.max_linear);
  r.positive(limits, "limits", "max_angular", c.controller.limits.max_angular);

  const YAML::Node goal = r.section(root, "goal");
  r.positive(goal, "goal", "max_age", c.loop.goal_max_age);
  r.positive(goal, "goal", "default_tolerance", c.controller.default_tolerance);
  r.positive(goal, "goal", "marble_radius", c.controller.marble_radius);
  r.positive(goal, "goal", "marble_margin", c.controller.scan.exclude_margin);

  const YAML::Node scan = r.section(root, "scan");
  r.positive(scan, "scan", "timeout", c.loop.scan_timeout);
  r.positive(scan, "scan", "max_range", c.controller.scan.max_range);
  r.positive(scan, "scan", "front_half_width", c.controller.scan.front_half_width);
  r.positive(scan, "scan", "side_min_angle", c.controller.scan.side_min_angle);
  r.positive(scan, "scan", "side_max_angle", c.controller.scan.side_max_angle);
  if (c.controller.scan.side_min_angle >= c.controller.scan.side_max_angle) {
    throw InputError(path, "scan.side_max_angle", "must be larger than scan.side_min_angle");
  }
  const YAML::Node pose = r.section(root, "pose");
  r.positive(pose, "pose", "max_age", c.loop.pose_max_age);

  const YAML::Node channels = r.section(root, "channels");
  r.text(channels, "channels", "scan", c.channels.scan);
  r.text(channels, "channels", "pose", c.channels.pose);
  r.text(channels, "channels", "goal", c.channels.goal);
  r.text(channels, "channels", "drive", c.channels.drive);
  return c;
}

}  // namespace marblebot::control
