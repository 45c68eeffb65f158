#include "common/scan_message.h"

namespace marblebot {

LaserScan fromMessage(const laser_scan_t& msg) {
  LaserScan scan;
  scan.utime = msg.utime;
  scan.tick = msg.tick;
  scan.angle_min = msg.angle_min;
  scan.angle_increment = msg.angle_increment;
  scan.range_min = msg.range_min;
  scan.range_max = msg.range_max;
  scan.mount = Vec2(msg.mount_x, msg.mount_y);
  scan.mount_height = msg.mount_height;
  scan.ranges = msg.ranges;
  return scan;
}

}  // namespace marblebot
