// Every parameter of the simulator, with the defaults of the original setup
// (../shared/reference-worlds/README.md). sim/sim.yaml lists them all; a config file may
// set any subset, and an unknown key or a bad value is a one-line InputError.
#pragma once

#include <string>

#include "sim/camera.h"
#include "sim/lidar.h"

namespace marblebot::sim {

struct PhysicsConfig {
  double step = 0.004;  // s (250 Hz)
  // dWorldStep (exact LCP) by default: with three bodies it costs about what QuickStep
  // does, and QuickStep's approximate motor constraints made a straight 5 m run drift
  // 1 degree in heading (docs/sim.md). quickstep: true selects dWorldQuickStep.
  bool quickstep = false;
  int iterations = 20;          // dWorldQuickStep iterations
  double gravity = 9.81;        // m/s², downwards
  double erp = 0.2;             // ODE error reduction parameter
  double cfm = 1e-5;            // ODE constraint force mixing
  double wheel_friction = 1.0;  // Coulomb mu, wheel on floor
  double wall_friction = 0.3;   // mu, robot against a wall
  double body_friction = 0.5;   // mu, chassis on floor (only if it tips)
  double contact_cfm = 1e-5;    // softness of every contact
  double contact_erp = 0.2;
  // A wall contact counts as a new collision only after this long without contact, so
  // one push against a wall (contacts flickering from step to step) is one collision.
  double collision_release = 0.1;  // s
  // Static walls: the occupancy grid itself as one ODE geom (sim/grid_collider.h), whose
  // cost per step does not grow with the map's wall cells. false: the whole map merged
  // into wall boxes in the hash space (before issue 10; kept for measurements).
  bool grid_collider = true;
};

struct RobotConfig {
  double chassis_length = 0.445;  // m, along x
  double chassis_width = 0.277;   // m
  double chassis_height = 0.17;   // m
  double chassis_mass = 5.67;     // kg
  double chassis_z = 0.16;        // m, centre above the floor
  double wheel_radius = 0.11;     // m
  double wheel_width = 0.05;      // m
  double wheel_mass = 1.5;        // kg
  double wheel_x = 0.1;           // m ahead of the robot centre
  double wheel_y = 0.17;          // m, left wheel at +y, right at -y
  double wheel_torque = 3.0;      // N·m, dParamFMax of each wheel motor
  double caster_radius = 0.04;    // m, frictionless sphere
  double caster_x = -0.2;         // m
};

struct DriveConfig {
  double max_linear = 1.2;        // m/s, commands are clamped to this
  double max_angular = 2.0;       // rad/s
  double reject_linear = 100.0;   // |v| beyond this is absurd: rejected, not clamped
  double reject_angular = 100.0;  // rad/s
  double deadman = 0.5;           // s of simulation time without a command => stop
  // The robot's motion controller ramps (v, w) towards the command at these rates, like
  // the Pioneer's firmware. Without it a reversal at full speed braked at the tyres' grip
  // (about 6 m/s²) and pitched the chassis up to 48°: with the centre of mass 0.1 m
  // behind the axle and 0.16 m up, it tips forward beyond 9.81 * 0.1 / 0.16 = 6.1 m/s².
  double max_linear_accel = 2.0;   // m/s²
  double max_angular_accel = 6.0;  // rad/s²
};

struct OdometryConfig {
  // Per-wheel multiplicative slip: each step each wheel's measured speed is scaled by
  // (1 + N(0, slip_sigma)); a systematic scale error on top (calibration error).
  double slip_sigma = 0.01;
  double left_scale = 1.0;
  double right_scale = 1.0;
};

struct TimingConfig {
  double tick_period = 0.1;       // s of simulation time: one control period
  double status_hz = 1.0;         // SIM_STATUS rate, wall time
  double lockstep_timeout = 2.0;  // s of wall time waiting for DRIVE in lockstep
  double expect_timeout = 30.0;   // s of wall time waiting for expected HEARTBEATs
};

struct MarbleConfig {
  double start_keepout = 0.6;  // m between the robot start and a marble's surface
  bool collect = true;         // remove marbles the robot touches
};

struct SimConfig {
  PhysicsConfig physics;
  RobotConfig robot;
  DriveConfig drive;
  OdometryConfig odometry;
  LidarConfig lidar;
  CameraConfig camera;
  bool lidar_enabled = true;
  bool camera_enabled = true;
  TimingConfig timing;
  MarbleConfig marbles;

  int stepsPerTick() const;
  // Sensor periods in ticks (a 10 Hz sensor at a 0.1 s tick fires every tick).
  int lidarEveryTicks() const;
  int cameraEveryTicks() const;
};

// Reads a YAML config over the defaults. Throws InputError(path, field, ...) on a missing
// file, a parse error, an unknown key, a wrong type or an out-of-range value.
SimConfig loadSimConfig(const std::string& path);
// Checks the cross-field constraints (step divides the tick, positive sizes, ...).
void validateSimConfig(const SimConfig& config, const std::string& source);
// Lockstep needs a SCAN every tick: its peers (control, the smoke drive) answer tick k
// when SCAN k arrives, so a tick without one would wait out the wall-clock timeout and
// the run would depend on the machine's speed. Throws InputError(source, "lidar.enabled"
// or "lidar.rate_hz", ...) otherwise (docs/sim.md "Time, ticks and modes").
void validateLockstepConfig(const SimConfig& config, const std::string& source);

}  // namespace marblebot::sim
