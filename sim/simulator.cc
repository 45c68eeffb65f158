#include "sim/simulator.h"

#include <cmath>

#include "common/rng.h"
#include "sim/marble_spawn.h"

namespace marblebot::sim {
namespace {
// Independent random streams derived from the run seed.
constexpr std::uint64_t kMarbleStream = 0, kOdometryStream = 1, kLidarStream = 2;
}  // namespace

Simulator::Simulator(World world, SimConfig config, std::uint64_t seed)
    : world_(std::move(world)), config_(std::move(config)), seed_(seed), drive_(config_.drive) {
  validateSimConfig(config_, "config");
  config_.camera.marble_colour = world_.marbles.colour;
  reset(seed);
}

Simulator::~Simulator() = default;

void Simulator::reset(std::optional<std::uint64_t> seed) {
  if (seed) seed_ = *seed;
  SpawnRules rules;
  rules.count = world_.marbles.count;
  rules.radius = world_.marbles.radius;
  rules.start_keepout = config_.marbles.start_keepout;
  rebuild(spawnMarbles(world_, rules, streamSeed(seed_, kMarbleStream)));
}

void Simulator::resetWithMarbles(std::vector<SceneMarble> marbles) {
  for (std::size_t i = 0; i < marbles.size(); ++i) marbles[i].id = static_cast<int>(i);
  rebuild(marbles);
}

void Simulator::rebuild(const std::vector<SceneMarble>& spawned) {
  marbles_.clear();
  for (const auto& m : spawned) marbles_.push_back({m, world_.roomAt(m.position), false});
  remaining_ = static_cast<int>(marbles_.size());
  events_.clear();
  physics_.reset();  // the old ODE world goes before the new one is made
  physics_ = std::make_unique<Physics>(world_, spawned, config_);
  odometry_ = std::make_unique<WheelOdometry>(config_.robot, config_.odometry, world_.robot_start,
                                              streamSeed(seed_, kOdometryStream));
  drive_.reset();
  profiled_ = {};
  lidar_noise_.seed(streamSeed(seed_, kLidarStream));
  tick_ = 0;
  steps_ = 0;
  collisions_ = 0;
  distance_ = 0.0;
}

std::int64_t Simulator::utime() const { return std::llround(simTime() * 1e6); }

bool Simulator::command(const DriveCommand& command) { return drive_.submit(command, simTime()); }

void Simulator::step() {
  profiled_ = rampTowards(profiled_, drive_.active(simTime()), config_.drive, config_.physics.step);
  const WheelSpeeds speeds = wheelSpeeds(profiled_, config_.robot);
  physics_->setWheelSpeeds(speeds.left, speeds.right);
  const Pose2D before = physics_->pose();
  const StepContacts contacts = physics_->step();
  ++steps_;
  const Pose2D after = physics_->pose();
  distance_ += std::hypot(after.x - before.x, after.y - before.y);
  odometry_->update(physics_->leftWheelRate(), physics_->rightWheelRate(), config_.physics.step);
  if (contacts.new_collision) ++collisions_;
  for (int id : contacts.collected) {
    MarbleState& m = marbles_[static_cast<std::size_t>(id)];
    if (m.collected) continue;
    m.collected = true;
    --remaining_;
    events_.push_back({utime(), id, m.marble.position, m.room, true, remaining_, marblesTotal()});
  }
}

void Simulator::advanceTick() {
  const int steps = config_.stepsPerTick();
  for (int i = 0; i < steps; ++i) step();
  ++tick_;
}

std::vector<MarbleEvent> Simulator::takeEvents() {
  std::vector<MarbleEvent> out;
  out.swap(events_);
  return out;
}

Scene Simulator::scene() const {
  Scene scene;
  scene.walls = &world_.grid;
  scene.wall_height = world_.wall_height;
  for (const auto& m : marbles_) {
    if (!m.collected) scene.marbles.push_back(m.marble);
  }
  return scene;
}

}  // namespace marblebot::sim
