#include "sim/physics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/grid_collider.h"
#include "sim/wall_boxes.h"

namespace marblebot::sim {
namespace {

// Static kinds first: the near callback orders a pair as (robot, static) by kind.
enum Kind { kFloor, kWall, kMarble, kChassis, kWheel, kTyre, kCaster };

constexpr int kMaxContacts = 4;
// The grid is one geom for all walls: a robot geom against a corner or between two
// walls gets contacts from several cells' rectangles in one pair.
constexpr int kMaxGridContacts = 8;

// ODE's global state: initialised once per process, closed at exit.
struct OdeLibrary {
  OdeLibrary() { dInitODE2(0); }
  ~OdeLibrary() { dCloseODE(); }
};

void rotationFromYaw(double yaw, dMatrix3 r) { dRFromAxisAndAngle(r, 0, 0, 1, yaw); }

}  // namespace

void ensureOde() { static OdeLibrary library; }

struct Physics::Tag {
  int kind = 0;
  int index = 0;
};

extern "C" {
static void odeNearCallback(void* data, dGeomID a, dGeomID b) {
  static_cast<Physics*>(data)->nearCallback(a, b);
}
}

Physics::Physics(const World& world, const std::vector<SceneMarble>& marbles,
                 const SimConfig& config)
    : config_(config) {
  ensureOde();
  // ODE's per-thread collision data (a no-op when this thread already has it), so
  // simulators may run in several threads.
  dAllocateODEDataForThread(dAllocateMaskAll);
  world_ = dWorldCreate();
  dWorldSetGravity(world_, 0, 0, -config.physics.gravity);
  dWorldSetERP(world_, config.physics.erp);
  dWorldSetCFM(world_, config.physics.cfm);
  dWorldSetQuickStepNumIterations(world_, config.physics.iterations);
  dWorldSetAutoDisableFlag(world_, 0);
  dWorldSetContactSurfaceLayer(world_, 0.001);
  static_space_ = dHashSpaceCreate(nullptr);
  // Cell sizes 2^-2 .. 2^7 m: marbles (1 m) and wall boxes (0.7 .. 85 m) spread over them.
  dHashSpaceSetLevels(static_space_, -2, 7);
  robot_space_ = dSimpleSpaceCreate(nullptr);
  contacts_ = dJointGroupCreate(0);
  buildStatic(world, marbles);
  buildRobot(world.robot_start);
}

Physics::~Physics() {
  grid_.reset();  // its geom first: destroying the space would destroy it too
  dJointGroupDestroy(contacts_);
  dSpaceDestroy(robot_space_);
  dSpaceDestroy(static_space_);
  dWorldDestroy(world_);
}

dGeomID Physics::addTagged(dGeomID geom, int kind, int index) {
  tags_.push_back(std::make_unique<Tag>(Tag{kind, index}));
  dGeomSetData(geom, tags_.back().get());
  return geom;
}

void Physics::buildWallBoxes(const World& world) {
  const double h = world.wall_height;
  std::vector<WallBox> boxes = borderBoxes(world.grid);
  for (const CellRect& rect : mergeWallCells(world.grid)) {
    boxes.push_back(toWallBox(world.grid, rect));
  }
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const WallBox& b = boxes[i];
    dGeomID geom = dCreateBox(static_space_, b.sx, b.sy, h);
    dGeomSetPosition(geom, b.cx, b.cy, 0.5 * h);
    addTagged(geom, kWall, static_cast<int>(i));
  }
  wall_box_count_ = boxes.size();
}

void Physics::buildStatic(const World& world, const std::vector<SceneMarble>& marbles) {
  addTagged(dCreatePlane(static_space_, 0, 0, 1, 0), kFloor, 0);
  if (config_.physics.grid_collider) {
    grid_ = std::make_unique<GridCollider>(world.grid, world.wall_height, static_space_);
    addTagged(grid_->geom(), kWall, 0);
  } else {
    buildWallBoxes(world);
  }
  int max_id = -1;
  for (const auto& m : marbles) max_id = std::max(max_id, m.id);
  marble_geoms_.assign(static_cast<std::size_t>(max_id + 1), nullptr);
  for (const auto& m : marbles) {
    dGeomID geom = dCreateSphere(static_space_, m.radius);
    dGeomSetPosition(geom, m.position.x(), m.position.y(), m.radius);
    addTagged(geom, kMarble, m.id);
    marble_geoms_[static_cast<std::size_t>(m.id)] = geom;
  }
}

void Physics::buildRobot(const Pose2D& start) {
  const RobotConfig& r = config_.robot;
  dMatrix3 yaw;
  rotationFromYaw(start.theta, yaw);

  chassis_ = dBodyCreate(world_);
  dMass mass;
  dMassSetBoxTotal(&mass, r.chassis_mass, r.chassis_length, r.chassis_width, r.chassis_height);
  dBodySetMass(chassis_, &mass);
  dBodySetPosition(chassis_, start.x, start.y, r.chassis_z);
  dBodySetRotation(chassis_, yaw);
  dGeomID box = dCreateBox(robot_space_, r.chassis_length, r.chassis_width, r.chassis_height);
  dGeomSetBody(box, chassis_);
  addTagged(box, kChassis, 0);

  // The caster: a sphere fixed to the chassis, touching the floor, without friction.
  dGeomID caster = dCreateSphere(robot_space_, r.caster_radius);
  dGeomSetBody(caster, chassis_);
  dGeomSetOffsetPosition(caster, r.caster_x, 0, r.caster_radius - r.chassis_z);
  addTagged(caster, kCaster, 0);

  // Wheels: cylinders whose axis (geom z) lies along the robot's y axis.
  dMatrix3 tilt, wheel_rotation;
  dRFromAxisAndAngle(tilt, 1, 0, 0, 0.5 * std::numbers::pi);
  dMultiply0(wheel_rotation, yaw, tilt, 3, 3, 3);
  const Vec2 axis = toParent(Pose2D{0, 0, start.theta}, Vec2{0, 1});
  auto make_wheel = [&](double side, int index, dJointID* hinge) {
    dBodyID wheel = dBodyCreate(world_);
    dMass m;
    dMassSetCylinderTotal(&m, r.wheel_mass, 3, r.wheel_radius, r.wheel_width);
    dBodySetMass(wheel, &m);
    const Vec2 at = toParent(start, Vec2{r.wheel_x, side * r.wheel_y});
    dBodySetPosition(wheel, at.x(), at.y(), r.wheel_radius);
    dBodySetRotation(wheel, wheel_rotation);
    // Two geoms per wheel: the cylinder meets walls; against the floor a sphere of the
    // same radius gives the one contact point under the axle a real tyre's patch has.
    // (The cylinder's rim contacts made the exact solver roll on the inner rim edge: the
    // effective track shrank by the wheel width and a spin ran 17 % fast.)
    dGeomID geom = dCreateCylinder(robot_space_, r.wheel_radius, r.wheel_width);
    dGeomSetBody(geom, wheel);
    addTagged(geom, kWheel, index);
    dGeomID tyre = dCreateSphere(robot_space_, r.wheel_radius);
    dGeomSetBody(tyre, wheel);
    addTagged(tyre, kTyre, index);
    *hinge = dJointCreateHinge(world_, nullptr);
    dJointAttach(*hinge, wheel, chassis_);
    dJointSetHingeAnchor(*hinge, at.x(), at.y(), r.wheel_radius);
    dJointSetHingeAxis(*hinge, axis.x(), axis.y(), 0);
    dJointSetHingeParam(*hinge, dParamFMax, r.wheel_torque);
    dJointSetHingeParam(*hinge, dParamVel, 0);
    return wheel;
  };
  left_ = make_wheel(+1, 0, &left_hinge_);
  right_ = make_wheel(-1, 1, &right_hinge_);
}

void Physics::setWheelSpeeds(double left, double right) {
  dJointSetHingeParam(left_hinge_, dParamVel, left);
  dJointSetHingeParam(right_hinge_, dParamVel, right);
}

void Physics::nearCallback(dGeomID a, dGeomID b) {
  const auto* ta = static_cast<const Tag*>(dGeomGetData(a));
  const auto* tb = static_cast<const Tag*>(dGeomGetData(b));
  // dSpaceCollide2 passes (robot, static) in either order.
  if (ta->kind < kChassis) {
    std::swap(a, b);
    std::swap(ta, tb);
  }
  // The tyre sphere stands in for the wheel on the floor only; walls and marbles meet the
  // wheel's cylinder (the sphere bulges 8.5 cm beyond it sideways).
  if ((ta->kind == kTyre) != (tb->kind == kFloor) && (ta->kind == kTyre || ta->kind == kWheel)) {
    return;
  }
  dContact contact[kMaxGridContacts];
  if (tb->kind == kMarble) {
    if (config_.marbles.collect && dCollide(a, b, 1, &contact[0].geom, sizeof(dContact)) > 0) {
      current_.collected.push_back(tb->index);
    }
    return;
  }
  const int n = dCollide(a, b, tb->kind == kWall && grid_ ? kMaxGridContacts : kMaxContacts,
                         &contact[0].geom, sizeof(dContact));
  if (n == 0) return;
  double mu = config_.physics.body_friction;
  bool rolling = false;
  if (tb->kind == kWall) {
    current_.wall_contact = true;
    mu = config_.physics.wall_friction;
  } else if (ta->kind == kTyre) {
    mu = config_.physics.wheel_friction;
    rolling = true;
  } else if (ta->kind == kCaster) {
    mu = 0.0;
  }
  // A tyre's friction pyramid is aligned with the wheel (rolling and sideways), not with
  // the world axes, so grip does not depend on the heading.
  dVector3 forward{0, 0, 0, 0};
  if (rolling) {
    const dReal* rot = dBodyGetRotation(chassis_);
    forward[0] = rot[0];
    forward[1] = rot[4];
    forward[2] = rot[8];
  }
  for (int i = 0; i < n; ++i) {
    dSurfaceParameters& s = contact[i].surface;
    s.mode = dContactSoftCFM | dContactSoftERP | dContactApprox1;
    if (rolling) {
      s.mode |= dContactFDir1;
      for (int k = 0; k < 3; ++k) contact[i].fdir1[k] = forward[k];
    }
    s.mu = mu;
    s.soft_cfm = config_.physics.contact_cfm;
    s.soft_erp = config_.physics.contact_erp;
    dJointID joint = dJointCreateContact(world_, contacts_, &contact[i]);
    dJointAttach(joint, dGeomGetBody(contact[i].geom.g1), dGeomGetBody(contact[i].geom.g2));
  }
}

StepContacts Physics::step() {
  current_ = {};
  dSpaceCollide2(reinterpret_cast<dGeomID>(robot_space_), reinterpret_cast<dGeomID>(static_space_),
                 this, &odeNearCallback);
  if (config_.physics.quickstep) {
    // QuickStep reorders constraints with ODE's one global RNG: each Physics keeps its own
    // stream of it, so runs are identical however many simulators a process steps.
    dRandSetSeed(ode_rand_seed_);
    dWorldQuickStep(world_, config_.physics.step);
    ode_rand_seed_ = dRandGetSeed();
  } else {
    dWorldStep(world_, config_.physics.step);
  }
  dJointGroupEmpty(contacts_);

  auto& ids = current_.collected;
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  for (int id : ids) dGeomDisable(marble_geoms_[static_cast<std::size_t>(id)]);

  const int release_steps =
      static_cast<int>(std::lround(config_.physics.collision_release / config_.physics.step));
  if (current_.wall_contact) {
    current_.new_collision = steps_since_wall_ > release_steps;
    steps_since_wall_ = 0;
  } else if (steps_since_wall_ < (1 << 30)) {
    ++steps_since_wall_;
  }
  return current_;
}

Pose2D Physics::pose() const {
  const dReal* p = dBodyGetPosition(chassis_);
  const dReal* r = dBodyGetRotation(chassis_);
  return {p[0], p[1], std::atan2(r[4], r[0])};
}

double Physics::forwardSpeed() const {
  const dReal* v = dBodyGetLinearVel(chassis_);
  const double theta = pose().theta;
  return v[0] * std::cos(theta) + v[1] * std::sin(theta);
}

double Physics::yawRate() const { return dBodyGetAngularVel(chassis_)[2]; }

double Physics::chassisHeight() const { return dBodyGetPosition(chassis_)[2]; }

double Physics::tilt() const {
  const dReal* r = dBodyGetRotation(chassis_);
  return std::acos(std::clamp(static_cast<double>(r[10]), -1.0, 1.0));
}

double Physics::leftWheelRate() const { return dJointGetHingeAngleRate(left_hinge_); }
double Physics::rightWheelRate() const { return dJointGetHingeAngleRate(right_hinge_); }

}  // namespace marblebot::sim
