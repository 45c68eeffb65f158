// The ODE world: floor plane, static wall boxes and marble spheres in one hash space, the
// robot's geoms in a space of their own collided against it with dSpaceCollide2 (robot
// against static only: measured 480x real time vs 130x with everything in one space).
//
// The robot after the Pioneer 2-DX: a chassis box, two driven wheels (cylinders) on hinge
// joints with velocity motors, and a frictionless caster sphere fixed to the chassis.
// Marbles are static geoms (no bodies): a marble any robot geom touches is collected,
// which disables its geom; it never pushes the robot.
#pragma once

#include <ode/ode.h>

#include <memory>
#include <vector>

#include "common/geometry.h"
#include "common/world.h"
#include "sim/config.h"
#include "sim/grid_collider.h"
#include "sim/scene.h"

namespace marblebot::sim {

// Initialises ODE once per process (dInitODE2; dCloseODE at exit).
void ensureOde();

// What one physics step produced.
struct StepContacts {
  std::vector<int> collected;  // marble ids touched this step, ascending
  bool new_collision = false;  // a wall contact started (after the release time)
  bool wall_contact = false;   // any robot geom touches a wall this step
};

class Physics {
 public:
  Physics(const World& world, const std::vector<SceneMarble>& marbles, const SimConfig& config);
  ~Physics();
  Physics(const Physics&) = delete;
  Physics& operator=(const Physics&) = delete;

  // Motor target speeds of the wheels, rad/s (forward positive).
  void setWheelSpeeds(double left, double right);
  // One step of config.physics.step seconds.
  StepContacts step();

  // The robot centre (chassis centre on the floor) and heading.
  Pose2D pose() const;
  // Forward speed of the robot centre (m/s) and yaw rate (rad/s), world truth.
  double forwardSpeed() const;
  double yawRate() const;
  // Height of the chassis centre and whether it is still upright (for tests and sanity).
  double chassisHeight() const;
  double tilt() const;  // rad between the chassis z axis and the vertical
  // Wheel hinge rates, rad/s (what the encoders measure).
  double leftWheelRate() const;
  double rightWheelRate() const;

  // Wall boxes in the static space (0 with the grid collider, which has one geom).
  std::size_t wallBoxCount() const { return wall_box_count_; }

  // Internal: ODE's near callback lands here.
  void nearCallback(dGeomID a, dGeomID b);

 private:
  struct Tag;
  void buildStatic(const World& world, const std::vector<SceneMarble>& marbles);
  void buildWallBoxes(const World& world);
  void buildRobot(const Pose2D& start);
  dGeomID addTagged(dGeomID geom, int kind, int index);

  SimConfig config_;
  dWorldID world_ = nullptr;
  dSpaceID static_space_ = nullptr;
  dSpaceID robot_space_ = nullptr;
  dJointGroupID contacts_ = nullptr;
  dBodyID chassis_ = nullptr, left_ = nullptr, right_ = nullptr;
  dJointID left_hinge_ = nullptr, right_hinge_ = nullptr;
  std::vector<std::unique_ptr<Tag>> tags_;
  std::vector<dGeomID> marble_geoms_;  // by marble id (null for ids not spawned)
  std::size_t wall_box_count_ = 0;
  std::unique_ptr<GridCollider> grid_;

  unsigned long ode_rand_seed_ = 0;  // this world's state of ODE's global RNG

  // Per step.
  StepContacts current_;
  // Collision events: steps since the last wall contact.
  int steps_since_wall_ = 1 << 30;
};

}  // namespace marblebot::sim
