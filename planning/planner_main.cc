// marblebot-planner: the mission as an LCM node. The map (and room labels) come from the
// world file, as a map server would give them; marbles only from MARBLES and MARBLE_EVENT.
// All decisions are in marblebot_mission (Mission); this file pairs the inputs of a tick,
// converts messages, drops bad ones (counted), and publishes GOAL and MISSION every tick,
// PATH on change.
//
// Lockstep (DESIGN.md): tick k is answered once POSE_TRUTH k is in and, with
// --wait-marbles (perception running), MARBLES k as well. Every pose tick is answered or
// counted as skipped (HEARTBEAT, exit summary); with --realtime LCM's queue is drained
// first and only the newest pose is answered, the others skipped.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <marblebot/heartbeat_t.hpp>
#include <marblebot/laser_scan_t.hpp>
#include <marblebot/marble_event_t.hpp>
#include <marblebot/marble_list_t.hpp>
#include <marblebot/mission_status_t.hpp>
#include <marblebot/nav_goal_t.hpp>
#include <marblebot/occupancy_grid_t.hpp>
#include <marblebot/path_t.hpp>
#include <marblebot/pose2d_t.hpp>
#include <marblebot/room_plan_t.hpp>
#include <marblebot/sim_control_t.hpp>
#include <marblebot/sim_status_t.hpp>
#include <nlohmann/json.hpp>
#include <optional>

#include "common/cli.h"
#include "common/latest_input.h"
#include "common/lcm_node.h"
#include "common/log.h"
#include "common/log_limit.h"
#include "common/pose_message.h"
#include "common/sim_status_message.h"
#include "common/world.h"
#include "planning/mission.h"
#include "planning/mission_messages.h"
#include "planning/path_planner.h"
#include "planning/room_graph.h"

namespace mb = marblebot;
namespace pl = marblebot::planning;

namespace {

constexpr const char* kName = "marblebot-planner";

struct Options {
  std::string world;
  std::string url;
  std::string pose_channel = "POSE_TRUTH";
  bool wait_marbles = false;
  bool realtime = false;
  bool quit_sim = false;
  bool segment = false;
  bool resume = false;
  double marbles_timeout = 0.0;  // s of sim time; 0: never stop for want of MARBLES
  std::string order = "nearest";
  std::string planner = "astar";
  pl::MissionConfig mission;
};

class PlannerNode {
 public:
  PlannerNode(const Options& options, const mb::World& world, const pl::RoomGraph& rooms,
              const pl::PathPlanner& planner)
      : options_(options),
        world_(world),
        mission_(rooms, planner, options.mission),
        node_(kName, options.url) {
    node_.subscribe<mb::pose2d_t>(options_.pose_channel,
                                  [this](const mb::pose2d_t& m) { onPose(m); });
    node_.subscribe<mb::marble_list_t>("MARBLES",
                                       [this](const mb::marble_list_t& m) { onMarbles(m); });
    node_.subscribe<mb::marble_event_t>("MARBLE_EVENT",
                                        [this](const mb::marble_event_t& m) { onEvent(m); });
    node_.subscribe<mb::room_plan_t>("ROOM_PLAN", [this](const mb::room_plan_t& m) { onPlan(m); });
    node_.subscribe<mb::laser_scan_t>("SCAN", [this](const mb::laser_scan_t& m) { onScan(m); });
    node_.subscribe<mb::heartbeat_t>("HEARTBEAT", [this](const mb::heartbeat_t& m) {
      if (m.node == "marblebot-sim" && m.state == "stopping") sim_stopping_ = true;
    });
    node_.subscribe<mb::sim_status_t>("SIM_STATUS",
                                      [this](const mb::sim_status_t& m) { onSimStatus(m); });
    node_.watchSim();
    if (options_.resume) {
      node_.subscribe<mb::occupancy_grid_t>("MAP",
                                            [this](const mb::occupancy_grid_t& m) { onMap(m); });
    }
    mb::logInfo(world_.name, ": ", rooms.rooms().size(), " rooms (",
                rooms.source() == pl::RoomSource::kLabelImage ? "label image" : "segmentation",
                "), ", rooms.doorways().size(), " doorways; pose from ", options_.pose_channel,
                options_.wait_marbles ? "; lockstep with perception (waits for MARBLES k)" : "");
  }

  int run() {
    node_.publishHeartbeat();  // lockstep waits for this before tick 0
    while (!sim_stopping_ && node_.spinOnce(100)) {
      if (!options_.realtime) continue;
      node_.drain();
      if (auto pose = latest_pose_.take()) node_.timeWork([&] { answer(*pose); });
    }
    const pl::MissionStatus& s = mission_.status();
    nlohmann::json summary = {{"world", world_.name},
                              {"state", s.state},
                              {"reason", s.end_reason},
                              {"marbles_collected", s.marbles_collected},
                              {"rooms_searched", s.rooms_searched},
                              {"rooms_given_up", s.rooms_given_up},
                              {"distance", s.distance},
                              {"sim_time", last_utime_ * 1e-6},
                              {"last_tick", last_tick_},
                              {"perception_silences", silence_log_.total()}};
    node_.publishHeartbeat();  // the final counts, before the summary that counts it
    summary["lcm"] = nlohmann::json::parse(node_.summaryJson());
    std::cout << summary.dump() << std::endl;
    mb::logInfo("stopping (mission ", s.state, "): ", node_.counters().messages_in,
                " messages in, ", node_.counters().decode_errors, " decode errors, ",
                node_.counters().dropped, " dropped; ", node_.ledger().summary());
    return s.state == "done" ? mb::kExitOk : mb::kExitFailure;
  }

 private:
  void drop(const std::string& channel, const std::string& why) {
    node_.countDropped();
    if (++drops_logged_ <= 20) mb::logWarn("dropped a message on ", channel, ": ", why);
  }

  void onScan(const mb::laser_scan_t& m) {
    // The mission plans on the map; SCAN is only checked (the tangent bug will use it).
    if (m.nranges != static_cast<int>(m.ranges.size())) drop("SCAN", "nranges: does not match");
  }

  void onPose(const mb::pose2d_t& m) {
    if (!mb::poseFromMessage(m)) return drop(options_.pose_channel, "pose is not finite");
    node_.ledger().received(options_.pose_channel, m.tick);
    if (options_.realtime) {
      if (latest_pose_.offer(m)) node_.ledger().skipped(options_.pose_channel, "superseded");
      return;
    }
    poses_[m.tick] = m;
    // Lockstep: the pose of tick k comes while perception still works on tick k, so the
    // sensors' cast of the step runs now, beside perception, not after its MARBLES k.
    if (options_.wait_marbles && poses_.size() == 1 && m.tick > last_tick_) {
      mission_.lookAhead(m.utime, mb::Pose2D{m.x, m.y, m.theta});
    }
    answerReady();
  }

  void onMap(const mb::occupancy_grid_t& m) {
    if (m.ncells != static_cast<int>(m.cells.size()) || m.width <= 0 || m.height <= 0 ||
        m.ncells != m.width * m.height || !(m.resolution > 0.0f)) {
      return drop("MAP", "ncells, width or height: do not match");
    }
    map_ = m;
  }

  // --resume: the mission under way, from perception's MAP (what has been seen) and
  // SIM_STATUS (marbles collected); true once taken over. Until both are in, poses wait.
  bool resumed() {
    if (!resume_pending_) return true;
    if (!map_ || !sim_status_) return false;
    const mb::occupancy_grid_t& g = *map_;
    const auto mapped_free = [&g](const mb::Vec2& p) {
      const int col = static_cast<int>(std::floor((p.x() - g.origin_x) / g.resolution));
      const int row = static_cast<int>(std::floor((p.y() - g.origin_y) / g.resolution));
      if (col < 0 || row < 0 || col >= g.width || row >= g.height) return false;
      const int v = g.cells[static_cast<std::size_t>(row) * g.width + col];
      return v >= 0 && v < 50;  // known and free: a marble there would have been in view
    };
    const int collected = sim_status_->marbles_total - sim_status_->marbles_remaining;
    const double seen = mission_.resume(mapped_free, collected, sim_status_->marbles_remaining);
    mb::logInfo("resumed the mission under way: ", static_cast<int>(seen * 100.0 + 0.5),
                " % of the floor already mapped, ", collected, " marbles collected, ",
                sim_status_->marbles_remaining, " remaining");
    resume_pending_ = false;
    return true;
  }

  void onMarbles(const mb::marble_list_t& m) {
    last_marbles_utime_ = std::max(last_marbles_utime_, m.utime);
    auto sightings = pl::sightingsFromMessage(m);
    if (!sightings) return drop("MARBLES", "nmarbles: does not match the list");
    for (const int id : sightings->not_finite) {
      drop("MARBLES", "marble " + std::to_string(id) + ": position is not finite");
    }
    std::vector<pl::MarbleSighting> list = std::move(sightings->marbles);
    if (!options_.wait_marbles) {
      mission_.onMarbles(m.utime, list);
      return;
    }
    node_.ledger().received("MARBLES", m.tick);
    marbles_[m.tick] = {m.utime, std::move(list)};
    answerReady();
  }

  void onEvent(const mb::marble_event_t& m) {
    bool bad = false;
    const auto where = pl::collectedAt(m, &bad);
    if (bad) return drop("MARBLE_EVENT", "position is not finite");
    if (!where) return;
    mission_.onCollected(*where, m.remaining);
    // Now: the last collection ends the mission, and the run, before any further tick,
    // so its MISSION (done) goes out at once, tagged with the last tick answered.
    for (const std::string& line : mission_.takeLog()) {
      mb::logInfo("t = ", m.utime * 1e-6, " s: ", line);
    }
    if (mission_.ended()) publishStatus(mission_.status(), m.utime, last_tick_);
  }

  // The simulator's count: --resume takes the mission over from it, and a collection whose
  // MARBLE_EVENT was lost is caught up from it (the last one would leave the run undone).
  void onSimStatus(const mb::sim_status_t& m) {
    const auto count = mb::simCountFromMessage(m);
    if (!count) return drop("SIM_STATUS", "marbles_remaining: not within 0..marbles_total");
    sim_status_ = m;
    if (resume_pending_) return;  // resumed() takes the count
    const bool was_ended = mission_.ended();
    mission_.onSimCount(count->collected, count->remaining);
    for (const std::string& line : mission_.takeLog()) {
      mb::logInfo("t = ", m.utime * 1e-6, " s: ", line);
    }
    if (mission_.ended() && !was_ended) publishStatus(mission_.status(), m.utime, last_tick_);
  }

  void onPlan(const mb::room_plan_t& m) {
    const auto rooms = pl::roomsFromMessage(m);
    if (!rooms) return drop("ROOM_PLAN", "nrooms: does not match the list");
    mb::logInfo("ROOM_PLAN from policy '", m.policy, "', ", m.nrooms, " rooms");
    mission_.setRoomPlan(*rooms, m.policy);
  }

  // Answers every tick whose inputs are all in, oldest first; older leftovers go.
  void answerReady() {
    while (!poses_.empty()) {
      const auto& [tick, pose] = *poses_.begin();
      if (tick <= last_tick_) {
        node_.ledger().skipped(options_.pose_channel, "stale");
        poses_.erase(poses_.begin());
        continue;
      }
      if (options_.wait_marbles) {
        // MARBLES of an older tick than this pose will not come any more.
        while (!marbles_.empty() && marbles_.begin()->first < tick) {
          node_.ledger().skipped("MARBLES", "no_pose");
          marbles_.erase(marbles_.begin());
        }
        auto it = marbles_.find(tick);
        if (it == marbles_.end()) {
          // Keep waiting unless a newer pose shows that perception skipped this tick.
          if (poses_.size() <= 5) return;
          drop("MARBLES", "none for tick " + std::to_string(tick));
          node_.ledger().skipped(options_.pose_channel, "no_marbles");
          poses_.erase(poses_.begin());
          continue;
        }
        mission_.onMarbles(it->second.first, it->second.second);
        node_.ledger().answered("MARBLES", tick);
        marbles_.erase(it);
      }
      const mb::pose2d_t m = pose;
      poses_.erase(poses_.begin());
      answer(m);
    }
  }

  // Perception silent (realtime, --marbles-timeout): a stop goal until MARBLES come again,
  // the mission not stepped, so the robot never drives on a view that is no longer there.
  bool perceptionSilent(const mb::pose2d_t& m) {
    const bool silent = options_.marbles_timeout > 0.0 && last_marbles_utime_ >= 0 &&
                        m.utime - last_marbles_utime_ > options_.marbles_timeout * 1e6;
    if (silent != perception_silent_) {
      perception_silent_ = silent;
      // A loaded machine makes short silences; the first few and then every 20th.
      if (silent && silence_log_.count()) {
        mb::logWarn("t = ", m.utime * 1e-6, " s: no MARBLES for ", options_.marbles_timeout,
                    " s of sim time: stopping until perception is back (", silence_log_.total(),
                    " times so far)");
      }
    }
    return silent;
  }

  void answer(const mb::pose2d_t& m) {
    if (!resumed()) {
      node_.ledger().skipped(options_.pose_channel, "restart");
      return;
    }
    if (perceptionSilent(m)) {
      mb::nav_goal_t stop{};
      stop.utime = m.utime;
      stop.tick = m.tick;
      stop.kind = mb::nav_goal_t::KIND_NONE;
      node_.publish("GOAL", stop);
      pl::MissionStatus s = mission_.status();
      s.state = "waiting_for_perception";
      publishStatus(s, m.utime, m.tick);
      last_tick_ = m.tick;
      last_utime_ = m.utime;
      node_.ledger().answered(options_.pose_channel, m.tick);
      node_.endTick();
      return;
    }
    const pl::MissionStep step = mission_.step(m.utime, mb::Pose2D{m.x, m.y, m.theta});
    for (const std::string& line : step.log) mb::logInfo("t = ", m.utime * 1e-6, " s: ", line);
    last_tick_ = m.tick;
    last_utime_ = m.utime;
    node_.ledger().answered(options_.pose_channel, m.tick);
    node_.setSimTime(m.utime);
    node_.setLastTick(m.tick);
    node_.setState(step.status.state);

    if (step.path) {
      mb::path_t path;
      path.utime = m.utime;
      path.planner = options_.planner;
      for (const mb::Vec2& p : *step.path) {
        mb::point2d_t q;
        q.x = p.x();
        q.y = p.y();
        path.points.push_back(q);
      }
      path.npoints = static_cast<int>(path.points.size());
      node_.publish("PATH", path);
    }
    mb::nav_goal_t goal{};
    goal.utime = m.utime;
    goal.tick = m.tick;
    goal.kind = static_cast<std::int8_t>(step.goal.kind);
    goal.x = step.goal.position.x();
    goal.y = step.goal.position.y();
    goal.target_id = step.goal.target_id;
    goal.tolerance = step.goal.tolerance;
    node_.publish("GOAL", goal);

    publishStatus(step.status, m.utime, m.tick);
    node_.endTick();

    if (step.ended && options_.quit_sim && !quit_sent_) {
      mb::sim_control_t quit{};
      quit.utime = m.utime;
      quit.command = mb::sim_control_t::COMMAND_QUIT;
      node_.publish("SIM_CONTROL", quit);
      quit_sent_ = true;
      mb::logInfo("mission ended: asked the simulator to quit");
    }
  }

  void publishStatus(const pl::MissionStatus& s, std::int64_t utime, std::int64_t tick) {
    mb::mission_status_t status;
    status.utime = utime;
    status.tick = tick;
    status.state = s.state;
    status.current_room = s.current_room;
    status.rooms_searched = s.rooms_searched;
    status.nsearched = static_cast<int>(status.rooms_searched.size());
    status.marbles_collected = s.marbles_collected;
    status.distance = s.distance;
    node_.publish("MISSION", status);
  }

  const Options& options_;
  const mb::World& world_;
  pl::Mission mission_;
  mb::LcmNode node_;
  std::map<std::int64_t, mb::pose2d_t> poses_;
  std::map<std::int64_t, std::pair<std::int64_t, std::vector<pl::MarbleSighting>>> marbles_;
  mb::LatestInput<mb::pose2d_t> latest_pose_;
  std::int64_t last_tick_ = -1;
  std::int64_t last_utime_ = 0;
  bool sim_stopping_ = false;
  bool resume_pending_ = options_.resume;
  std::optional<mb::occupancy_grid_t> map_;
  std::optional<mb::sim_status_t> sim_status_;
  std::int64_t last_marbles_utime_ = -1;
  bool perception_silent_ = false;
  mb::LogLimit silence_log_{5, 20};
  bool quit_sent_ = false;
  int drops_logged_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "marblebot-planner: the mission. Searches every room (viewpoints that cover its free\n"
      "floor), collects every marble perception reports, finishes fast. Map and room labels\n"
      "from the world file; marbles from MARBLES, MARBLE_EVENT and SIM_STATUS (the\n"
      "simulator's count). Subscribes the pose (POSE_TRUTH), MARBLES, MARBLE_EVENT,\n"
      "SIM_STATUS, SCAN, ROOM_PLAN; publishes GOAL and MISSION every tick, PATH on change.\n"
      "Exit 0 when the mission is done, 1 otherwise."};
  Options o;
  mb::addLcmUrlOption(app, o.url);
  app.add_option("--world", o.world, "world YAML or floor-plan PNG (its map and rooms only)")
      ->required();
  app.add_option("--pose-channel", o.pose_channel, "pose source channel")->capture_default_str();
  app.add_flag("--wait-marbles", o.wait_marbles,
               "lockstep with perception: answer tick k only once MARBLES k is in");
  app.add_flag("--realtime", o.realtime,
               "realtime: answer only the newest pose waiting, count the others as skipped")
      ->excludes("--wait-marbles");
  app.add_flag("--quit-sim", o.quit_sim, "ask the simulator to quit when the mission ends");
  app.add_flag("--resume", o.resume,
               "take over a mission under way (a restart): rooms perception's MAP already "
               "covers count as searched, marbles collected from SIM_STATUS");
  app.add_option("--marbles-timeout", o.marbles_timeout,
                 "realtime with perception: a stop goal while MARBLES are older than this "
                 "(s of sim time; 0: never)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--segment", o.segment, "segment the map into rooms even when it has labels");
  app.add_option("--order", o.order, "room order without a ROOM_PLAN: nearest or fixed")
      ->check(CLI::IsMember({"nearest", "fixed"}))
      ->capture_default_str();
  app.add_option("--planner", o.planner, "path planner: astar or roadmap")
      ->check(CLI::IsMember({"astar", "roadmap"}))
      ->capture_default_str();
  app.add_option("--plan-wait", o.mission.plan_wait, "s of sim time to wait for ROOM_PLAN")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--time-budget", o.mission.time_budget, "s of sim time for the mission")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--search-target", o.mission.search_target,
                 "fraction of a room's free cells to see before it counts as searched")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  return mb::runMain(kName, app, argc, argv, [&] {
    o.url = mb::resolveLcmUrl(o.url);
    o.mission.fallback_order =
        o.order == "fixed" ? pl::RoomOrder::kFixed : pl::RoomOrder::kNearestFirst;
    const mb::World world = mb::loadWorld(o.world);
    pl::RoomGraphOptions room_options;
    room_options.segment = o.segment;
    const pl::RoomGraph rooms = pl::buildRoomGraph(world, room_options);
    pl::PlannerConfig planner_config;
    planner_config.kind =
        o.planner == "roadmap" ? pl::PlannerKind::kRoadmap : pl::PlannerKind::kAStar;
    const auto planner = pl::makePathPlanner(world.grid, planner_config);
    PlannerNode node(o, world, rooms, *planner);
    return node.run();
  });
}
