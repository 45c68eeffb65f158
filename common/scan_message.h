// laser_scan_t -> LaserScan, for the nodes that feed a scan to their part's library.
#pragma once

#include <marblebot/laser_scan_t.hpp>

#include "common/laser_scan.h"

namespace marblebot {

LaserScan fromMessage(const laser_scan_t& msg);

}  // namespace marblebot
