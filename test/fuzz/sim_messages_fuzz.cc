// libFuzzer: marblebot-sim's handlers (sim/sim_node.cc) on a sequence of messages on DRIVE,
// SIM_CONTROL and HEARTBEAT, over smallworld: the node's decode (decodeMessage), the
// lockstep gate (LockstepGate::offer, any tick), the simulator's own command check
// (Simulator::command, the one that rejects NaN and absurd commands), a tick of physics
// after each DRIVE, and SIM_CONTROL's reset with any seed. One simulator serves every
// input; each input starts from its reset with seed 1.
#include <marblebot/drive_command_t.hpp>
#include <marblebot/heartbeat_t.hpp>
#include <marblebot/sim_control_t.hpp>

#include "common/lcm_node.h"
#include "common/world.h"
#include "sim/lockstep_gate.h"
#include "sim/simulator.h"
#include "test/fuzz/fuzz_support.h"

namespace mb = marblebot;
namespace sm = marblebot::sim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static sm::Simulator sim(
      mb::loadWorld(std::string(MARBLEBOT_SOURCE_DIR) + "/worlds/smallworld.yaml"), sm::SimConfig{},
      1);
  sim.reset(1);
  sm::LockstepGate gate(1.0);
  gate.expect(0);
  int ticks = 0;
  mb::fuzz::forEachMessage(data, size, 3, [&](int channel, const std::vector<std::uint8_t>& bytes) {
    switch (channel) {
      case 0: {
        mb::drive_command_t m;
        if (!mb::decodeMessage(bytes.data(), bytes.size(), m)) return;
        const sm::DriveCommand command{m.linear, m.angular};
        (void)gate.offer(m.tick, command);
        if (gate.answered()) (void)gate.take();
        if (sim.command(command) && ++ticks <= 20) {  // a bounded run per input
          sim.advanceTick();
          gate.expect(sim.tick());
        }
        return;
      }
      case 1: {
        mb::sim_control_t m;
        if (!mb::decodeMessage(bytes.data(), bytes.size(), m)) return;
        if (m.command == mb::sim_control_t::COMMAND_RESET) {
          sim.reset(m.has_seed ? static_cast<std::uint64_t>(m.seed) : sim.seed());
          gate.clear();
          gate.expect(0);
        }
        return;
      }
      default: {
        mb::heartbeat_t m;
        (void)mb::decodeMessage(bytes.data(), bytes.size(), m);  // the node names it heard
      }
    }
  });
  return 0;
}
