// libFuzzer: marblebot-control's handlers (control/control_node.cc) on a sequence of
// messages on SCAN, POSE_TRUTH and GOAL: the node's decode (decodeMessage, as LcmNode's
// subscriptions), its checks (scanProblem, poseProblem, goalProblem) and, for what passes,
// ControlLoop with the real FuzzyLite engine, in lockstep (wait for GOAL) or not.
#include <marblebot/laser_scan_t.hpp>
#include <marblebot/nav_goal_t.hpp>
#include <marblebot/pose2d_t.hpp>

#include "common/lcm_node.h"
#include "common/scan_message.h"
#include "control/control_config.h"
#include "control/control_loop.h"
#include "test/fuzz/fuzz_support.h"

namespace mb = marblebot;
namespace ctl = marblebot::control;

namespace {

void handle(ctl::ControlLoop& loop, int channel, const std::vector<std::uint8_t>& bytes) {
  switch (channel) {
    case 0: {
      mb::laser_scan_t m;
      if (!mb::decodeMessage(bytes.data(), bytes.size(), m)) return;
      const ctl::Scan scan = mb::fromMessage(m);
      if (ctl::scanProblem(scan)) return;
      (void)loop.offerScan(scan);
      return;
    }
    case 1: {
      mb::pose2d_t m;
      if (!mb::decodeMessage(bytes.data(), bytes.size(), m)) return;
      if (ctl::poseProblem(m.x, m.y, m.theta, m.v, m.omega)) return;
      (void)loop.onPose({m.utime, {m.x, m.y, m.theta}, m.v, m.omega});
      return;
    }
    default: {
      mb::nav_goal_t m;
      if (!mb::decodeMessage(bytes.data(), bytes.size(), m)) return;
      if (ctl::goalProblem(m.kind, m.x, m.y, m.tolerance)) return;
      ctl::Goal goal;
      goal.utime = m.utime;
      goal.kind = static_cast<ctl::GoalKind>(m.kind);
      goal.position = mb::Vec2(m.x, m.y);
      goal.tolerance = m.tolerance;
      (void)loop.offerGoal(goal, m.tick);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const ctl::ControlConfig config = ctl::defaultControlConfig();
  static ctl::FuzzyController controller(config.controller);
  ctl::LoopConfig loop_config = config.loop;
  loop_config.wait_for_goal = size > 0 && (data[size - 1] & 1) != 0;
  ctl::ControlLoop loop(controller, loop_config);
  mb::fuzz::forEachMessage(data, size, 3, [&](int channel, const std::vector<std::uint8_t>& bytes) {
    handle(loop, channel, bytes);
  });
  return 0;
}
