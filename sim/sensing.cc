// The simulator's sensors: the pure lidar and camera of marblebot_sim_sensors, fed with
// the live Scene. Kept apart so the physics builds and tests without them.
#include "sim/camera.h"
#include "sim/lidar.h"
#include "sim/simulator.h"

namespace marblebot::sim {

void Simulator::scan(std::vector<float>* ranges) {
  castScan(scene(), truePose(), config_.lidar, &lidar_noise_, ranges);
}

void Simulator::camera(RgbImage* image) {
  renderCamera(scene(), truePose(), config_.camera, image);
}

}  // namespace marblebot::sim
