// marblebot-smoke-drive: drives the simulator from a script, without the rest of the
// stack. It answers every SCAN with a DRIVE tagged with the scan's tick (so it is a
// lockstep peer too: run the sim with --expect marblebot-smoke-drive), timing the script
// on the simulation time of the scans. Exits when the sim says it is stopping.
#include <yaml-cpp/yaml.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>
#include <marblebot/drive_command_t.hpp>
#include <marblebot/heartbeat_t.hpp>
#include <marblebot/laser_scan_t.hpp>
#include <marblebot/sim_control_t.hpp>

#include "common/cli.h"
#include "common/input_error.h"
#include "common/lcm_node.h"
#include "common/log.h"
#include "sim/drive_script.h"

namespace {

using namespace marblebot;
using Clock = std::chrono::steady_clock;

struct Settings {
  std::string script = "forward 2 s, turn 90 deg, forward 3 s";
  sim::ScriptSpeeds speeds;
};

// --config FILE: { script: "...", speed: m/s, turn_rate: rad/s }
void readConfig(const std::string& path, Settings* s) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InputError(path, "", std::string("cannot read: ") + e.what());
  }
  if (!root.IsMap()) throw InputError(path, "", "expected a mapping");
  for (const auto& entry : root) {
    const std::string key = entry.first.Scalar();
    try {
      if (key == "script") {
        s->script = entry.second.as<std::string>();
      } else if (key == "speed") {
        s->speeds.linear = entry.second.as<double>();
      } else if (key == "turn_rate") {
        s->speeds.angular = entry.second.as<double>();
      } else {
        throw InputError(path, key, "unknown key (script, speed, turn_rate)");
      }
    } catch (const YAML::Exception&) {
      throw InputError(path, key, "wrong type");
    }
  }
}

int run(const Settings& settings, const std::string& name, const std::string& url, bool quit_sim,
        double idle_exit, double period) {
  const auto segments = sim::parseDriveScript(settings.script, settings.speeds);
  const double duration = sim::scriptDuration(segments);
  LcmNode node(name, url);
  std::int64_t start_utime = -1, last_utime = -1;
  bool done = false, sim_stopping = false;
  auto last_scan = Clock::now();
  node.subscribe<laser_scan_t>("SCAN", [&](const laser_scan_t& scan) {
    last_scan = Clock::now();
    if (start_utime < 0 || scan.utime < last_utime) {  // first scan, or the sim was reset
      if (start_utime >= 0) logInfo("the sim was reset: starting the script again");
      start_utime = scan.utime;
      done = false;
    }
    last_utime = scan.utime;
    const double elapsed = 1e-6 * static_cast<double>(scan.utime - start_utime);
    // Held for one tick: the script's mean over it, so turns end at the right angle.
    const sim::DriveCommand c = sim::scriptCommandOver(segments, elapsed, period);
    drive_command_t drive;
    drive.utime = scan.utime;
    drive.tick = scan.tick;
    drive.linear = c.linear;
    drive.angular = c.angular;
    node.publish("DRIVE", drive);
    node.setLastTick(scan.tick);
    node.setSimTime(scan.utime);
    if (!done && elapsed >= duration) {
      done = true;
      logInfo("script done at t = ", 1e-6 * static_cast<double>(scan.utime), " s");
    }
    if (done && quit_sim) {
      sim_control_t quit{};
      quit.utime = scan.utime;
      quit.command = sim_control_t::COMMAND_QUIT;
      node.publish("SIM_CONTROL", quit);
    }
  });
  node.subscribe<heartbeat_t>("HEARTBEAT", [&](const heartbeat_t& beat) {
    if (beat.node == "marblebot-sim" && beat.state == "stopping") sim_stopping = true;
  });
  logInfo("script: ", segments.size(), " segments, ", duration, " s");
  while (!sim_stopping && node.spinOnce(100)) {
    const double idle = std::chrono::duration<double>(Clock::now() - last_scan).count();
    if (start_utime >= 0 && idle_exit > 0 && idle > idle_exit) {
      logWarn("no SCAN for ", idle_exit, " s of wall time: the sim is gone, exiting");
      return kExitFailure;
    }
  }
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  Settings settings;
  std::string config, url, name = "marblebot-smoke-drive";
  bool quit_sim = false;
  double idle_exit = 10.0;
  double period = 0.1;
  CLI::App app{
      "marblebot-smoke-drive: answers every SCAN with a DRIVE from a script played on "
      "simulation time (a lockstep peer: run marblebot-sim --expect marblebot-smoke-drive). "
      "Script items, comma-separated: 'forward|back N s|m', 'turn|left|right N deg|rad', "
      "'wait N s'. Exits 0 when the sim stops."};
  app.add_option("--script", settings.script, "the drive script")->capture_default_str();
  app.add_option("--speed", settings.speeds.linear, "m/s for forward/back")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--turn-rate", settings.speeds.angular, "rad/s for turns")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--config", config,
                 "YAML with script, speed, turn_rate (command-line flags override it)");
  app.add_option("--name", name, "node name in HEARTBEAT")->capture_default_str();
  app.add_flag("--quit-sim", quit_sim, "send SIM_CONTROL quit once the script is done");
  app.add_option("--idle-exit", idle_exit,
                 "exit 1 after this many wall seconds without SCAN once scans came (0: never)")
      ->capture_default_str();
  app.add_option("--period", period,
                 "s of simulation time one DRIVE is held (the sim's tick); each DRIVE is the "
                 "script's mean over it")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  marblebot::addLcmUrlOption(app, url);
  return marblebot::runMain("marblebot-smoke-drive", app, argc, argv, [&] {
    if (!config.empty()) {
      Settings from_file;
      readConfig(config, &from_file);
      if (app.count("--script") == 0) settings.script = from_file.script;
      if (app.count("--speed") == 0) settings.speeds.linear = from_file.speeds.linear;
      if (app.count("--turn-rate") == 0) settings.speeds.angular = from_file.speeds.angular;
    }
    return run(settings, name, marblebot::resolveLcmUrl(url), quit_sim, idle_exit, period);
  });
}
