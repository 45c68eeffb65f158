#include "sim/config.h"

#include <cmath>
#include <functional>
#include <map>
#include <variant>

#include "common/config_file.h"
#include "common/input_error.h"

namespace marblebot::sim {
namespace {

// A config field: where it lives in SimConfig and its type.
using FieldRef = std::variant<double*, int*, bool*>;
using Section = std::map<std::string, FieldRef>;

std::map<std::string, Section> sections(SimConfig& c) {
  auto& p = c.physics;
  auto& r = c.robot;
  auto& d = c.drive;
  auto& o = c.odometry;
  auto& l = c.lidar;
  auto& k = c.camera;
  auto& t = c.timing;
  auto& m = c.marbles;
  return {
      {"physics",
       {{"step", &p.step},
        {"quickstep", &p.quickstep},
        {"iterations", &p.iterations},
        {"gravity", &p.gravity},
        {"erp", &p.erp},
        {"cfm", &p.cfm},
        {"wheel_friction", &p.wheel_friction},
        {"wall_friction", &p.wall_friction},
        {"body_friction", &p.body_friction},
        {"contact_cfm", &p.contact_cfm},
        {"contact_erp", &p.contact_erp},
        {"collision_release", &p.collision_release},
        {"grid_collider", &p.grid_collider}}},
      {"robot",
       {{"chassis_length", &r.chassis_length},
        {"chassis_width", &r.chassis_width},
        {"chassis_height", &r.chassis_height},
        {"chassis_mass", &r.chassis_mass},
        {"chassis_z", &r.chassis_z},
        {"wheel_radius", &r.wheel_radius},
        {"wheel_width", &r.wheel_width},
        {"wheel_mass", &r.wheel_mass},
        {"wheel_x", &r.wheel_x},
        {"wheel_y", &r.wheel_y},
        {"wheel_torque", &r.wheel_torque},
        {"caster_radius", &r.caster_radius},
        {"caster_x", &r.caster_x}}},
      {"drive",
       {{"max_linear", &d.max_linear},
        {"max_angular", &d.max_angular},
        {"reject_linear", &d.reject_linear},
        {"reject_angular", &d.reject_angular},
        {"deadman", &d.deadman},
        {"max_linear_accel", &d.max_linear_accel},
        {"max_angular_accel", &d.max_angular_accel}}},
      {"odometry",
       {{"slip_sigma", &o.slip_sigma},
        {"left_scale", &o.left_scale},
        {"right_scale", &o.right_scale}}},
      {"lidar",
       {{"enabled", &c.lidar_enabled},
        {"beams", &l.beams},
        {"angle_min", &l.angle_min},
        {"angle_max", &l.angle_max},
        {"range_min", &l.range_min},
        {"range_max", &l.range_max},
        {"mount_x", &l.mount_x},
        {"mount_height", &l.mount_height},
        {"noise_sigma", &l.noise_sigma},
        {"rate_hz", &l.rate_hz}}},
      {"camera",
       {{"enabled", &c.camera_enabled},
        {"width", &k.width},
        {"height", &k.height},
        {"hfov", &k.hfov},
        {"mount_x", &k.mount_x},
        {"mount_height", &k.mount_height},
        {"clip_far", &k.clip_far},
        {"rate_hz", &k.rate_hz}}},
      {"timing",
       {{"tick_period", &t.tick_period},
        {"status_hz", &t.status_hz},
        {"lockstep_timeout", &t.lockstep_timeout},
        {"expect_timeout", &t.expect_timeout}}},
      {"marbles", {{"start_keepout", &m.start_keepout}, {"collect", &m.collect}}},
  };
}

void require(bool ok, const std::string& source, const std::string& field,
             const std::string& message) {
  if (!ok) throw InputError(source, field, message);
}

int everyTicks(double rate_hz, double tick_period) {
  return std::max(1, static_cast<int>(std::lround(1.0 / (rate_hz * tick_period))));
}

}  // namespace

int SimConfig::stepsPerTick() const {
  return static_cast<int>(std::lround(timing.tick_period / physics.step));
}
int SimConfig::lidarEveryTicks() const { return everyTicks(lidar.rate_hz, timing.tick_period); }
int SimConfig::cameraEveryTicks() const { return everyTicks(camera.rate_hz, timing.tick_period); }

void validateSimConfig(const SimConfig& c, const std::string& s) {
  require(c.physics.step > 0 && c.physics.step <= 0.02, s, "physics.step",
          "must be in (0, 0.02] s");
  require(c.physics.iterations >= 1, s, "physics.iterations", "must be >= 1");
  require(c.timing.tick_period > 0, s, "timing.tick_period", "must be > 0");
  const double steps = c.timing.tick_period / c.physics.step;
  require(std::fabs(steps - std::round(steps)) < 1e-6, s, "timing.tick_period",
          "must be a whole number of physics steps");
  for (const auto& [v, f] : {std::pair{c.physics.wheel_friction, "physics.wheel_friction"},
                             {c.physics.wall_friction, "physics.wall_friction"},
                             {c.physics.body_friction, "physics.body_friction"},
                             {c.physics.cfm, "physics.cfm"},
                             {c.physics.contact_cfm, "physics.contact_cfm"},
                             {c.physics.collision_release, "physics.collision_release"},
                             {c.odometry.slip_sigma, "odometry.slip_sigma"},
                             {c.lidar.noise_sigma, "lidar.noise_sigma"}}) {
    require(v >= 0, s, f, "must be >= 0");
  }
  const auto& r = c.robot;
  for (const auto& [v, f] : {std::pair{r.chassis_length, "robot.chassis_length"},
                             {r.chassis_width, "robot.chassis_width"},
                             {r.chassis_height, "robot.chassis_height"},
                             {r.chassis_mass, "robot.chassis_mass"},
                             {r.wheel_radius, "robot.wheel_radius"},
                             {r.wheel_width, "robot.wheel_width"},
                             {r.wheel_mass, "robot.wheel_mass"},
                             {r.wheel_y, "robot.wheel_y"},
                             {r.wheel_torque, "robot.wheel_torque"},
                             {r.caster_radius, "robot.caster_radius"},
                             {c.drive.max_linear, "drive.max_linear"},
                             {c.drive.max_angular, "drive.max_angular"},
                             {c.drive.deadman, "drive.deadman"},
                             {c.drive.max_linear_accel, "drive.max_linear_accel"},
                             {c.drive.max_angular_accel, "drive.max_angular_accel"},
                             {c.odometry.left_scale, "odometry.left_scale"},
                             {c.odometry.right_scale, "odometry.right_scale"},
                             {c.lidar.rate_hz, "lidar.rate_hz"},
                             {c.lidar.range_max, "lidar.range_max"},
                             {c.camera.rate_hz, "camera.rate_hz"},
                             {c.camera.hfov, "camera.hfov"},
                             {c.camera.clip_far, "camera.clip_far"},
                             {c.timing.status_hz, "timing.status_hz"},
                             {c.timing.lockstep_timeout, "timing.lockstep_timeout"},
                             {c.timing.expect_timeout, "timing.expect_timeout"}}) {
    require(v > 0, s, f, "must be > 0");
  }
  require(r.chassis_z - 0.5 * r.chassis_height > 0, s, "robot.chassis_z",
          "the chassis must clear the floor");
  require(c.drive.reject_linear >= c.drive.max_linear, s, "drive.reject_linear",
          "must be >= drive.max_linear");
  require(c.drive.reject_angular >= c.drive.max_angular, s, "drive.reject_angular",
          "must be >= drive.max_angular");
  require(c.lidar.beams >= 2, s, "lidar.beams", "must be >= 2");
  require(c.lidar.angle_max > c.lidar.angle_min, s, "lidar.angle_max", "must be > angle_min");
  require(c.lidar.range_min >= 0 && c.lidar.range_min < c.lidar.range_max, s, "lidar.range_min",
          "must be in [0, range_max)");
  require(c.camera.width >= 1 && c.camera.width <= 4096, s, "camera.width", "must be 1..4096");
  require(c.camera.height >= 1 && c.camera.height <= 4096, s, "camera.height", "must be 1..4096");
  require(c.camera.hfov < 3.1, s, "camera.hfov", "must be < 3.1 rad");
  require(c.marbles.start_keepout >= 0, s, "marbles.start_keepout", "must be >= 0");
}

void validateLockstepConfig(const SimConfig& c, const std::string& s) {
  require(c.lidar_enabled, s, "lidar.enabled",
          "lockstep needs a SCAN every tick (its peers answer SCAN ticks): must be true");
  const int every = c.lidarEveryTicks();
  require(every == 1, s, "lidar.rate_hz",
          "lockstep needs a SCAN every tick (its peers answer SCAN ticks): the lidar fires every " +
              std::to_string(every) + " ticks; must be at least 1 / timing.tick_period");
}

SimConfig loadSimConfig(const std::string& path) {
  ConfigMap root = ConfigMap::load(path);
  SimConfig config;
  for (const auto& [name, fields] : sections(config)) {
    ConfigMap section = root.section(name);
    for (const auto& [key, ref] : fields) {
      std::visit([&, &k = key](auto* field) { section.read(k, field); }, ref);
    }
    section.finish();
  }
  root.finish();
  validateSimConfig(config, path);
  return config;
}

}  // namespace marblebot::sim
