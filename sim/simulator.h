// The whole simulated world in one plain C++ object, no LCM: physics, drive, marbles,
// odometry and the sensors, advanced one tick (control period) at a time. The node
// (sim_node.cc) moves messages in and out of it; tests and benchmarks drive it directly.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "common/world.h"
#include "sim/camera.h"
#include "sim/config.h"
#include "sim/drive.h"
#include "sim/odometry.h"
#include "sim/physics.h"
#include "sim/scene.h"

namespace marblebot::sim {

struct MarbleEvent {
  std::int64_t utime = 0;  // simulation time of the step that touched it
  int id = 0;
  Vec2 position;
  int room = 0;
  bool collected = true;
  int remaining = 0;
  int total = 0;
};

struct MarbleState {
  SceneMarble marble;
  int room = 0;
  bool collected = false;
};

struct Twist {
  double linear = 0.0;   // m/s
  double angular = 0.0;  // rad/s
};

class Simulator {
 public:
  Simulator(World world, SimConfig config, std::uint64_t seed);
  ~Simulator();

  // Back to tick 0 with fresh marbles from `seed` (the current seed when absent).
  void reset(std::optional<std::uint64_t> seed = std::nullopt);
  // Back to tick 0 with exactly these marbles (ids 0..n-1 in order), for tests and tools
  // that need marbles at known places.
  void resetWithMarbles(std::vector<SceneMarble> marbles);

  // A DRIVE command, stamped with the current simulation time; false if rejected.
  bool command(const DriveCommand& command);
  // Steps physics through one tick (stepsPerTick steps).
  void advanceTick();
  // One physics step (advanceTick is stepsPerTick of these).
  void step();

  std::int64_t tick() const { return tick_; }
  std::int64_t steps() const { return steps_; }
  double simTime() const { return steps_ * config_.physics.step; }
  std::int64_t utime() const;

  Pose2D truePose() const { return physics_->pose(); }
  Twist trueTwist() const { return {physics_->forwardSpeed(), physics_->yawRate()}; }
  Pose2D odomPose() const { return odometry_->pose(); }
  Twist odomTwist() const { return {odometry_->linear(), odometry_->angular()}; }
  const Physics& physics() const { return *physics_; }

  const std::vector<MarbleState>& marbles() const { return marbles_; }
  int marblesTotal() const { return static_cast<int>(marbles_.size()); }
  int marblesRemaining() const { return remaining_; }
  bool allCollected() const { return remaining_ == 0 && !marbles_.empty(); }
  // Events since the last call, in the order they happened.
  std::vector<MarbleEvent> takeEvents();

  std::int64_t wallCollisions() const { return collisions_; }
  long rejectedCommands() const { return drive_.rejected(); }
  double distanceDriven() const { return distance_; }
  // The command in force (after validation, clamping and the deadman) ...
  DriveCommand activeCommand() const { return drive_.active(simTime()); }
  // ... and what the wheels follow: it, ramped at the acceleration limits.
  DriveCommand profiledCommand() const { return profiled_; }

  std::uint64_t seed() const { return seed_; }
  const World& world() const { return world_; }
  const SimConfig& config() const { return config_; }

  // What the sensors see now: walls and the marbles still in play.
  Scene scene() const;
  bool lidarDue() const { return config_.lidar_enabled && tick_ % config_.lidarEveryTicks() == 0; }
  bool cameraDue() const {
    return config_.camera_enabled && tick_ % config_.cameraEveryTicks() == 0;
  }
  // The sensors at the current pose (sensing.cc; needs marblebot_sim_sensors).
  void scan(std::vector<float>* ranges);
  void camera(RgbImage* image);

 private:
  void rebuild(const std::vector<SceneMarble>& marbles);

  World world_;
  SimConfig config_;
  std::uint64_t seed_ = 0;
  std::unique_ptr<Physics> physics_;
  std::unique_ptr<WheelOdometry> odometry_;
  DriveState drive_;
  DriveCommand profiled_;  // the ramped command the wheels follow
  std::mt19937_64 lidar_noise_;
  std::vector<MarbleState> marbles_;
  std::vector<MarbleEvent> events_;
  int remaining_ = 0;
  std::int64_t tick_ = 0;
  std::int64_t steps_ = 0;
  std::int64_t collisions_ = 0;
  double distance_ = 0.0;
};

}  // namespace marblebot::sim
