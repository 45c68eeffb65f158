// Delivery of ROOM_PLAN, in lockstep without a race: the learner plans before it joins,
// waits for the planner's first HEARTBEAT (sent once the planner has subscribed), sends
// ROOM_PLAN, and only then sends its own first HEARTBEAT. The simulator does not start
// tick 0 before it has heard the learner (--expect), so the plan is in the planner's
// socket before POSE_TRUTH 0: the mission starts on tick 0 with the plan, every run.
// ROOM_PLAN is sent again on every MISSION that still says "waiting" (a late planner).
#include "learning/learner_node.h"

#include <chrono>
#include <cmath>
#include <iostream>
#include <marblebot/heartbeat_t.hpp>
#include <marblebot/marble_event_t.hpp>
#include <marblebot/mission_status_t.hpp>
#include <marblebot/room_plan_t.hpp>
#include <nlohmann/json.hpp>

#include "common/lcm_node.h"
#include "common/log.h"
#include "common/sim_status_message.h"
#include "common/world.h"
#include "learning/event_message.h"
#include "learning/find_store.h"
#include "learning/run_tracker.h"
#include "learning/world_graph.h"

namespace marblebot::learning {
namespace {

constexpr const char* kName = "marblebot-learner";

std::string list(const std::vector<int>& v) {
  std::string s;
  for (int x : v) s += (s.empty() ? "" : " ") + std::to_string(x);
  return s;
}

class LearnerNode {
 public:
  LearnerNode(const NodeOptions& options, const World& world, const planning::RoomGraph& rooms,
              FindStore store, std::string store_path, const Plan& plan)
      : options_(options),
        world_(world),
        store_(std::move(store)),
        store_path_(std::move(store_path)),
        plan_(plan),
        tracker_([&rooms](double x, double y) { return rooms.roomAt(Vec2(x, y)); }),
        node_(kName, options.url) {
    node_.subscribe<heartbeat_t>("HEARTBEAT", [this](const heartbeat_t& m) { onHeartbeat(m); });
    node_.subscribe<mission_status_t>("MISSION",
                                      [this](const mission_status_t& m) { onMission(m); });
    node_.subscribe<marble_event_t>("MARBLE_EVENT",
                                    [this](const marble_event_t& m) { onEvent(m); });
    node_.subscribe<sim_status_t>("SIM_STATUS", [this](const sim_status_t& m) { onSimStatus(m); });
    node_.watchSim();
    if (!options_.observe) tracker_.setPlan(plan_.policy, plan_.rollout.order);
  }

  int run() {
    if (!options_.observe) waitForPlanner();
    node_.setState(options_.observe ? "observing" : "planned");
    node_.publishHeartbeat();
    while (!sim_stopping_ && node_.spinOnce(100)) {
    }
    if (mission_ended_ || sim_stopping_) record();
    // The simulator is ending: stay a moment, so that a launcher sees the simulator end
    // first (tools/launch lets the planner finish after it), unless told to stop.
    const auto linger = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (sim_stopping_ && std::chrono::steady_clock::now() < linger && node_.spinOnce(100)) {
    }
    const RunRecord& run = tracker_.record();
    const double t90 = timeToFraction(run, 0.9);
    nlohmann::json summary = {
        {"world", world_.name},
        {"policy", options_.observe ? "" : plan_.policy},
        {"order", plan_.rollout.order},
        {"expected_reward", plan_.rollout.discounted_return},
        {"gap", plan_.gap()},
        {"recorded", recorded_},
        {"not_recorded", not_recorded_},
        {"runs", store_.runs(world_.name).size()},
        {"collected", run.collected},
        {"total", run.total},
        {"time_90", t90 >= 0.0 ? nlohmann::json(t90) : nlohmann::json(nullptr)},
        {"times", run.times},
        {"store", store_path_}};
    node_.publishHeartbeat();  // the final counts, before the summary that counts it
    summary["lcm"] = nlohmann::json::parse(node_.summaryJson());
    std::cout << summary.dump() << std::endl;
    logInfo("stopping: ", node_.counters().messages_in, " messages in, ",
            node_.counters().decode_errors, " decode errors, ", node_.counters().dropped,
            " dropped");
    return recorded_ || !not_recorded_.empty() || !mission_started_ ? 0 : 1;
  }

 private:
  void waitForPlanner() {
    const auto start = std::chrono::steady_clock::now();
    while (!plan_sent_ && !LcmNode::stopRequested()) {
      node_.lcm().handleTimeout(100);  // no HEARTBEAT of our own yet: see the file comment
      const double waited =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (waited > options_.planner_wait) {
        logWarn("no HEARTBEAT from marblebot-planner within ", options_.planner_wait,
                " s: going on; ROOM_PLAN goes out when MISSION says waiting");
        return;
      }
    }
  }

  void sendPlan() {
    room_plan_t m;
    m.utime = last_utime_;
    m.policy = plan_.policy;
    m.rooms = plan_.rollout.order;
    m.nrooms = static_cast<int>(m.rooms.size());
    m.expected_reward = plan_.rollout.discounted_return;
    node_.publish("ROOM_PLAN", m);
    if (!plan_sent_) logInfo("ROOM_PLAN sent (", plan_.policy, "): ", list(m.rooms));
    plan_sent_ = true;
  }

  void onHeartbeat(const heartbeat_t& m) {
    if (m.node == "marblebot-planner" && !options_.observe && !mission_started_ && !plan_sent_)
      sendPlan();
    if (m.node == "marblebot-sim" && m.state == "stopping") sim_stopping_ = true;
  }

  void onMission(const mission_status_t& m) {
    last_utime_ = m.utime;
    tracker_.setSimTime(m.utime * 1e-6);
    if (m.state == "waiting") {
      if (!options_.observe && !mission_started_) sendPlan();
      return;
    }
    mission_started_ = true;
    if (m.state == "done" || m.state == "failed") {
      if (!mission_ended_)
        logInfo("mission ", m.state, ": ", tracker_.record().collected, " marbles found");
      mission_ended_ = true;
      record();
    }
  }

  void onEvent(const marble_event_t& m) {
    const auto event = eventFromMessage(m);
    if (!event) {
      node_.countDropped();
      if (++drops_logged_ <= 5)
        logWarn("dropped a message on MARBLE_EVENT: id, counts or position out of range");
      return;
    }
    last_utime_ = std::max(last_utime_, m.utime);
    if (recorded_) return;  // the run is in the store already
    tracker_.offer(*event);
  }

  // The simulator's count of collected marbles: the check that no MARBLE_EVENT was lost.
  void onSimStatus(const sim_status_t& m) {
    const auto count = simCountFromMessage(m);
    if (!count) {
      node_.countDropped();
      if (++drops_logged_ <= 5)
        logWarn("dropped a message on SIM_STATUS: marbles_remaining not within 0..marbles_total");
      return;
    }
    sim_collected_ = std::max(sim_collected_, count->collected);
  }

  // The run goes into the store once its mission has ended (a crash before loses it). A run
  // whose collections were not all heard (MARBLE_EVENT lost on the way) is left out: the
  // rooms of the lost ones would count as empty, and the store would understate them.
  void record() {
    if (recorded_ || !not_recorded_.empty()) return;
    const int heard = tracker_.record().collected;
    if (sim_collected_ > heard) {
      not_recorded_ = std::to_string(sim_collected_ - heard) + " of " +
                      std::to_string(sim_collected_) + " collections not heard on MARBLE_EVENT";
      logWarn("the run is not recorded: ", not_recorded_,
              " (the simulator's count); their rooms would count as empty");
      return;
    }
    recorded_ = true;
    store_.addRun(world_.name, tracker_.record());
    try {
      store_.save(store_path_);
      logInfo("run ", store_.runs(world_.name).size(), " recorded in ", store_path_, ": ",
              tracker_.record().collected, " finds");
    } catch (const std::exception& e) {
      logError(e.what());
    }
  }

  const NodeOptions& options_;
  const World& world_;
  FindStore store_;
  std::string store_path_;
  const Plan& plan_;
  RunTracker tracker_;
  LcmNode node_;
  std::int64_t last_utime_ = 0;
  bool plan_sent_ = false;
  bool mission_started_ = false;
  bool mission_ended_ = false;
  bool sim_stopping_ = false;
  bool recorded_ = false;
  std::string not_recorded_;  // why the run was left out of the store
  int sim_collected_ = 0;     // from SIM_STATUS
  int drops_logged_ = 0;
};

}  // namespace

int runLearnerNode(const NodeOptions& options) {
  const std::string store_path = options.store.empty() ? FindStore::defaultPath() : options.store;
  FindStore store = FindStore::load(store_path);  // before anything else: a bad store is exit 2
  const World world = loadWorld(options.world);
  planning::RoomGraphOptions room_options;
  room_options.segment = options.segment;
  const planning::RoomGraph rooms = planning::buildRoomGraph(world, room_options);
  WorldGraph graph = worldGraph(world, rooms, options.params);
  if (!graph.unreachable.empty())
    logWarn("rooms the start cannot reach, left out: ", list(graph.unreachable));
  const auto probability =
      roomProbabilities(store.totals(world.name), graph.areas, options.prior_strength);
  for (std::size_t i = 0; i < graph.spec.labels.size(); ++i)
    graph.spec.p[i] = probability.at(graph.spec.labels[i]);
  const RoomMdp mdp(graph.spec);
  const Plan plan = makePlan(mdp, options.plan);
  if (plan.completed) {
    logWarn(
        "the optimal policy loops before visiting every room: the rest in the heuristic's order");
  }
  if (plan.fell_back)
    logWarn("Q-learning's greedy policy loops without visiting every room: DP's order instead");
  std::string ps;
  for (const auto& [room, p] : probability)
    ps += " " + std::to_string(room) + ":" + std::to_string(p).substr(0, 5);
  logInfo(world.name, ": ", mdp.rooms(), " rooms, ", store.runs(world.name).size(), " runs in ",
          store_path, "; p", ps);
  logInfo("plan ", plan.policy, ": ", list(plan.rollout.order), "; return ",
          plan.rollout.discounted_return,
          plan.optimum ? ", " + std::to_string(100.0 * plan.gap()) + " % below DP's " +
                             std::to_string(*plan.optimum)
                       : std::string(", DP infeasible (more than 16 rooms)"),
          " (", plan.seconds, " s)");
  LearnerNode node(options, world, rooms, std::move(store), store_path, plan);
  return node.run();
}

}  // namespace marblebot::learning
