#include "sim/messages.h"

namespace marblebot::sim {

laser_scan_t toScanMessage(const Simulator& sim, const std::vector<float>& ranges) {
  const LidarConfig& c = sim.config().lidar;
  laser_scan_t scan;
  scan.utime = sim.utime();
  scan.tick = sim.tick();
  scan.angle_min = static_cast<float>(c.angle_min);
  scan.angle_increment = static_cast<float>(c.angleIncrement());
  scan.range_min = static_cast<float>(c.range_min);
  scan.range_max = static_cast<float>(c.range_max);
  scan.mount_x = static_cast<float>(c.mount_x);
  scan.mount_y = 0.0f;
  scan.mount_height = static_cast<float>(c.mount_height);
  scan.nranges = static_cast<std::int32_t>(ranges.size());
  scan.ranges = ranges;
  return scan;
}

image_t toImageMessage(const Simulator& sim, const RgbImage& image) {
  const CameraConfig& c = sim.config().camera;
  image_t msg;
  msg.utime = sim.utime();
  msg.tick = sim.tick();
  msg.width = image.width;
  msg.height = image.height;
  msg.row_stride = 3 * image.width;
  msg.pixel_format = image_t::PIXEL_FORMAT_RGB8;
  msg.fx = static_cast<float>(c.fx());
  msg.fy = static_cast<float>(c.fy());
  msg.cx = static_cast<float>(c.cx());
  msg.cy = static_cast<float>(c.cy());
  msg.mount_x = static_cast<float>(c.mount_x);
  msg.mount_height = static_cast<float>(c.mount_height);
  msg.size = static_cast<std::int32_t>(image.rgb.size());
  msg.data = image.rgb;
  return msg;
}

pose2d_t toPoseMessage(const Simulator& sim, const Pose2D& pose, const Twist& twist) {
  pose2d_t msg;
  msg.utime = sim.utime();
  msg.tick = sim.tick();
  msg.x = pose.x;
  msg.y = pose.y;
  msg.theta = wrapAngle(pose.theta);
  msg.v = twist.linear;
  msg.omega = twist.angular;
  return msg;
}

marble_event_t toEventMessage(const MarbleEvent& e) {
  marble_event_t msg;
  msg.utime = e.utime;
  msg.id = e.id;
  msg.x = e.position.x();
  msg.y = e.position.y();
  msg.room = e.room;
  msg.collected = e.collected;
  msg.remaining = e.remaining;
  msg.total = e.total;
  return msg;
}

sim_status_t toStatusMessage(const Simulator& sim, const std::string& mode, bool paused,
                             double real_time_factor) {
  sim_status_t msg;
  msg.utime = sim.utime();
  msg.tick = sim.tick();
  msg.real_time_factor = real_time_factor;
  msg.mode = mode;
  msg.paused = paused;
  msg.marbles_remaining = sim.marblesRemaining();
  msg.marbles_total = sim.marblesTotal();
  msg.wall_collisions = sim.wallCollisions();
  msg.rejected_commands = sim.rejectedCommands();
  return msg;
}

}  // namespace marblebot::sim
