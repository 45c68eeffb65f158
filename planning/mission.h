// The mission: search every room, collect every marble seen, finish fast.
//
// Values in, values out, one step per tick (the node moves LCM messages in and out):
//   in:  the room order (ROOM_PLAN, or a fallback after plan_wait), fused marbles
//        (MARBLES: world frame, stable ids), collections (MARBLE_EVENT), the pose;
//   out: the GOAL of this tick, the PATH when it changed, the MISSION status, log lines.
//
// How it runs:
// - Rooms in order. A room's viewpoints (planning/viewpoints.h) are visited best first
//   (most unseen cells per metre of travel) until the SeenGrid, updated every tick from the
//   true sensor footprint along the driven path, covers `search_target` of the room's free
//   cells; then the room is searched. A room already covered when its turn comes is
//   searched at once.
// - A marble in MARBLES that is neither collected nor given up diverts the robot: a path to
//   it, the last stretch as a KIND_MARBLE goal (control drives into it; the simulator
//   collects it on touch). Then the search resumes where it was. Confirmed marbles
//   (both sensors) come first; a candidate (one sensor) is approached along its path only
//   until it is confirmed (then it is chased like any other) or perception drops it.
// - Every target is reached along a planned path (PathPlanner), followed with a lookahead
//   waypoint. No progress for `blocked_time`, or off the path: replan; after
//   `max_replans` the target is given up. A target the planner rejects (in a wall,
//   unreachable) is given up at once. Every give-up is a log line naming the target, and
//   MISSION's state says "unreachable" on that tick; the mission moves on.
// - Done when every room is searched (or given up) and no seen marble is left, or when the
//   simulator reports none remaining. Failed when the time budget is out.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/geometry.h"
#include "planning/coverage.h"
#include "planning/path_planner.h"
#include "planning/room_graph.h"
#include "planning/viewpoints.h"

namespace marblebot::planning {

enum class RoomOrder { kNearestFirst, kFixed };
const char* roomOrderName(RoomOrder order);

struct MissionConfig {
  RoomOrder fallback_order = RoomOrder::kNearestFirst;  // when no ROOM_PLAN came in time
  double plan_wait = 1.0;                               // s of sim time to wait for ROOM_PLAN
  double time_budget = 1500.0;  // s of sim time, then the mission has failed
  double search_target = 0.95;  // fraction of a room's free cells seen ⇒ searched
  // A viewpoint that would add fewer unseen cells than this fraction of its room is
  // not worth the drive.
  double min_gain = 0.01;
  double viewpoint_tolerance = 0.6;  // m: a viewpoint is reached this close
  double blocked_time = 5.0;         // s without `progress_step` of progress ⇒ replan
  double progress_step = 0.5;        // m along the path (or closer to the target)
  int max_replans = 2;               // per target, then it is given up
  int marble_attempts = 2;           // stuck approaches to one marble before it is given up
  double marble_retry = 60.0;        // s before a stuck marble is tried again
  double marble_match = 1.2;         // m: a collection this close is that marble
  double marble_forget = 2.0;        // s missing from MARBLES ⇒ forgotten
  double marble_approach = 3.0;      // m of path left: the goal becomes KIND_MARBLE
  // A sighting whose centre is this close to a wall cannot be a marble (radius 0.5 m,
  // spawned clear of walls) less the fusion's error: a circle fitted to a wall arc.
  double marble_min_clearance = 0.3;  // m
  // The robot centre this close to a marble's reported centre has driven through where it
  // should stand (a real one is collected on touch, 0.5 m + half the chassis away): there
  // is no marble there (a phantom of fusion), given up at once instead of circling on it.
  double marble_phantom = 0.4;  // m
  SensorFootprint sensors;
  ViewpointConfig viewpoints;
  PathFollower::Config follow{2.5, 1.5, 0.3, 1.0};
};

enum class GoalKind : std::int8_t { kNone = 0, kWaypoint = 1, kRoom = 2, kMarble = 3 };

struct MissionGoal {
  GoalKind kind = GoalKind::kNone;
  Vec2 position = Vec2::Zero();
  int target_id = -1;  // room label or marble id
  double tolerance = 0.0;
};

struct MissionStatus {
  std::string state = "waiting";  // waiting, searching, collecting, unreachable, done, failed
  int current_room = 0;
  std::vector<int> rooms_searched;  // in the order they were searched
  std::vector<int> rooms_given_up;
  int marbles_collected = 0;
  double distance = 0.0;   // m driven (sum of pose displacements)
  std::string end_reason;  // once ended: all_rooms_searched, all_collected, time_budget
};

struct MissionStep {
  MissionGoal goal;
  std::optional<std::vector<Vec2>> path;  // set when the path changed
  MissionStatus status;
  std::vector<std::string> log;  // events worth a log line
  bool ended = false;
};

struct MarbleSighting {
  int id = -1;
  Vec2 position = Vec2::Zero();
  // Seen by both sensors (MARBLES source FUSED). A candidate one sensor alone has seen
  // (source LIDAR or CAMERA, low confidence) may be an arc of a ragged wall or a cone fitted
  // to a sliver: the mission heads for it, which brings it into the other sensor's view, but
  // never drives into it (no KIND_MARBLE goal) until it is confirmed; perception drops it
  // from MARBLES when the other sensor refutes it.
  bool confirmed = true;
};

class Mission {
 public:
  // `rooms` and `planner` must outlive the mission.
  Mission(const RoomGraph& rooms, const PathPlanner& planner, MissionConfig config);

  // ROOM_PLAN: the order to search; unknown labels are logged and skipped, rooms it does
  // not name follow it nearest-first. Ignored once the search has begun.
  void setRoomPlan(const std::vector<int>& order, const std::string& policy);
  // MARBLES of this tick (the whole fused list).
  void onMarbles(std::int64_t utime, const std::vector<MarbleSighting>& marbles);
  // MARBLE_EVENT: a marble was collected at `position`; `remaining` left in the world.
  // An event whose collection the count below already has is not counted again; one
  // that follows lost events counts them too (each event says how many are left).
  void onCollected(const Vec2& position, int remaining);
  // SIM_STATUS: the simulator's own count. MARBLE_EVENT goes out once, over UDP; when it
  // is lost the count catches up, and a run whose last event was lost still ends done
  // (the simulator publishes a last SIM_STATUS as it stops).
  void onSimCount(int collected, int remaining);

  MissionStep step(std::int64_t utime, const Pose2D& pose);
  // The sensors' cast of step(utime, pose), done ahead: the node calls it as soon as the
  // pose is in, while perception still works on the same tick (lockstep). A step with
  // the same utime and pose then marks what it found instead of casting; any other step
  // casts as before. The same cells either way: what is seen only grows (steps and
  // resume add to it), and the cast keeps every visible cell not seen when it ran.
  void lookAhead(std::int64_t utime, const Pose2D& pose);

  // A restarted planner takes over a mission under way (before its first step): every
  // free floor cell that `mapped` says perception's map already knows counts as seen, so
  // a room covered before the restart is searched at once when its turn comes;
  // `collected` marbles are already in (the simulator's count), `remaining` left
  // (< 0: unknown). Returns the fraction of the floor now seen.
  template <class Mapped>
  double resume(Mapped&& mapped, int collected, int remaining);
  // Log lines of the calls since the last step (step returns them too).
  std::vector<std::string> takeLog();

  const MissionStatus& status() const { return status_; }
  bool ended() const { return phase_ == Phase::kDone || phase_ == Phase::kFailed; }
  const SeenGrid& seen() const { return seen_; }

 private:
  enum class Phase { kWaiting, kSearching, kCollecting, kDone, kFailed };
  enum class MarbleState { kPending, kCollected, kGivenUp };
  struct Marble {
    Vec2 position;
    std::int64_t last_seen = 0;
    MarbleState state = MarbleState::kPending;
    bool confirmed = true;         // by both sensors (see MarbleSighting)
    bool flagged = false;          // its implausible position was logged once
    int attempts = 0;              // approaches that got stuck
    std::int64_t retry_utime = 0;  // not chased again before this
  };
  struct Target {
    GoalKind kind = GoalKind::kWaypoint;  // kWaypoint: a viewpoint; kMarble: a marble
    Vec2 position;
    int id = -1;  // marble id, or the viewpoint's candidate index
    int replans = 0;
    std::optional<PathFollower> follower;
    double best_remaining = 0.0;  // m, the least path length left seen so far
    std::int64_t progress_utime = 0;
  };

  void log(std::string line) { pending_log_.push_back(std::move(line)); }
  void buildRoomQueue(const Vec2& robot);
  void updateMarbles(std::int64_t utime);
  std::optional<int> nearestPendingMarble(const Vec2& robot) const;
  // Why a sighting cannot be a marble where it is now, or empty: too close to a wall of
  // the map for a marble to stand there (a circle fitted to a wall, a far camera
  // detection). Judged afresh each time: the fused estimate improves as the robot nears.
  std::string implausible(const Vec2& marble) const;
  std::string targetName() const;
  // The target is abandoned (a marble stays given up; a viewpoint counts as failed).
  void giveUpTarget();
  // Makes `target` current with a path to it; false (given up) when there is none.
  bool startTarget(Target target, const Vec2& robot, std::int64_t utime);
  bool plan(const Vec2& robot, std::int64_t utime, const std::string& what);
  // Picks the next target (a marble, else a viewpoint of the current or a later room);
  // false when nothing is left.
  bool chooseTarget(const Vec2& robot, std::int64_t utime);
  bool nextViewpoint(const Vec2& robot, std::int64_t utime);
  int minGainCells() const;
  void enterRoom(int label);
  void finishRoom(const std::string& why);
  // Follows the target, writing this tick's goal; false when it stopped being the target.
  bool follow(const Vec2& robot, std::int64_t utime, MissionGoal* goal);
  void end(Phase phase, const std::string& reason);
  // The fewest marbles left that MARBLE_EVENT or SIM_STATUS has said; none ends the mission.
  void noteRemaining(int remaining);
  void updateState();  // status_.state from the phase

  const RoomGraph& rooms_;
  const PathPlanner& planner_;
  MissionConfig config_;
  cv::Mat clearance_;  // of rooms_.grid(), for the viewpoint candidates
  SeenGrid seen_;

  Phase phase_ = Phase::kWaiting;
  MissionStatus status_;
  std::optional<std::int64_t> start_utime_;
  std::optional<Vec2> last_position_;
  std::optional<std::vector<int>> room_plan_;
  std::string plan_policy_;
  std::deque<int> room_queue_;
  // Each room's candidate viewpoints, computed when the room is first entered (casting
  // every candidate's view is the slow part of entering a room). They depend only on the
  // map, the rooms and config_.viewpoints, so copies of a Mission share them.
  using ViewCache = std::map<int, std::shared_ptr<const RoomViews>>;
  std::shared_ptr<ViewCache> view_cache_ = std::make_shared<ViewCache>();
  std::shared_ptr<const RoomViews> views_;  // of the current room
  std::vector<bool> views_used_;
  int views_done_ = 0;    // viewpoints of the current room reached (or seen on the way)
  int views_failed_ = 0;  // and given up
  std::optional<Target> target_;
  std::map<int, Marble> marbles_;
  std::vector<Vec2> given_up_marbles_;  // positions: a re-detected marble there stays given up
  int remaining_ = -1;                  // from MARBLE_EVENT or SIM_STATUS; -1 before the first
  std::int64_t now_utime_ = 0;          // of the current step
  std::optional<std::vector<Vec2>> new_path_;
  bool unreachable_this_tick_ = false;
  std::vector<std::string> pending_log_;
  struct Look {
    std::int64_t utime;
    Pose2D pose;
    std::vector<int> cells;
  };
  std::optional<Look> look_ahead_;
};

template <class Mapped>
double Mission::resume(Mapped&& mapped, int collected, int remaining) {
  const GridMap& grid = rooms_.grid();
  std::size_t free = 0;
  for (int row = 0; row < grid.height(); ++row) {
    for (int col = 0; col < grid.width(); ++col) {
      const Pixel p{col, row};
      if (grid.at(p) != Cell::kFree) continue;
      ++free;
      if (mapped(grid.pixelCentre(p))) seen_.markSeen(row * grid.width() + col);
    }
  }
  status_.marbles_collected = collected;
  if (remaining >= 0) remaining_ = remaining;
  return free == 0 ? 1.0 : static_cast<double>(seen_.countSeen()) / static_cast<double>(free);
}

}  // namespace marblebot::planning
