// The mission state machine on the real room graph and path planner, with a kinematic
// robot standing in for control and the simulator: each tick it moves 0.1 m straight
// towards the GOAL (what control does on a collision-free path's lookahead point). Marble
// sightings and collections are injected as perception and the simulator would send them.
#include "planning/mission.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "common/clearance.h"
#include "common/world.h"
#include "planning/path_planner.h"
#include "planning/room_graph.h"

namespace marblebot::planning {
namespace {

constexpr std::int64_t kTick = 100'000;  // µs

std::int64_t micros(double seconds) {
  return static_cast<std::int64_t>(std::llround(seconds * 1e6));
}

bool anyLine(const std::vector<std::string>& log, const std::string& words) {
  return std::any_of(log.begin(), log.end(),
                     [&](const std::string& l) { return l.find(words) != std::string::npos; });
}

// A map in metres: a rectangle of free floor with walls round it, plus extra wall boxes.
struct Box {
  double x0, y0, x1, y1;
};
GridMap boxMap(double w, double h, const std::vector<Box>& walls) {
  const double s = 0.1;
  const int cols = static_cast<int>(w / s), rows = static_cast<int>(h / s);
  std::vector<Cell> cells(static_cast<std::size_t>(cols * rows), Cell::kFree);
  GridMap grid(cols, rows, s, Vec2(0, 0), cells);
  std::vector<Cell> out = cells;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const Vec2 p = grid.pixelCentre({c, r});
      bool wall = r < 2 || c < 2 || r >= rows - 2 || c >= cols - 2;
      for (const Box& b : walls)
        wall |= p.x() >= b.x0 && p.x() <= b.x1 && p.y() >= b.y0 && p.y() <= b.y1;
      if (wall) out[static_cast<std::size_t>(r * cols + c)] = Cell::kOccupied;
    }
  }
  return GridMap(cols, rows, s, Vec2(0, 0), out);
}

// Labels: room 1 west of x_split, room 2 east of it (free cells only).
cv::Mat splitLabels(const GridMap& grid, double x_split) {
  cv::Mat labels(grid.height(), grid.width(), CV_32S, cv::Scalar(0));
  for (int r = 0; r < grid.height(); ++r) {
    for (int c = 0; c < grid.width(); ++c) {
      if (grid.at(Pixel{c, r}) != Cell::kFree) continue;
      labels.at<int>(r, c) = grid.pixelCentre({c, r}).x() < x_split ? 1 : 2;
    }
  }
  return labels;
}

struct Trace {
  std::vector<std::string> log;
  std::vector<MissionStep> steps;
  Pose2D pose;
  int ticks = 0;
};

// Steps the mission until it ends (or max_ticks), moving the kinematic robot; `each`
// runs before every step (inject sightings, collections).
template <class Each>
Trace drive(Mission& mission, Pose2D pose, int max_ticks, Each&& each, bool frozen = false) {
  Trace run;
  for (int k = 0; k < max_ticks && !mission.ended(); ++k) {
    const std::int64_t utime = k * kTick;
    each(utime, pose);
    MissionStep s = mission.step(utime, pose);
    run.log.insert(run.log.end(), s.log.begin(), s.log.end());
    if (!frozen && s.goal.kind != GoalKind::kNone) {
      const Vec2 d = s.goal.position - Vec2(pose.x, pose.y);
      const double n = d.norm();
      if (n > 1e-9) {
        const double move = std::min(0.1, n);
        pose.x += move * d.x() / n;
        pose.y += move * d.y() / n;
        pose.theta = std::atan2(d.y(), d.x());
      }
    }
    run.steps.push_back(std::move(s));
    run.ticks = k + 1;
  }
  run.pose = pose;
  return run;
}
Trace drive(Mission& mission, Pose2D pose, int max_ticks) {
  return drive(mission, pose, max_ticks, [](std::int64_t, const Pose2D&) {});
}

struct SmallWorld : ::testing::Test {
  SmallWorld()
      : world(loadWorld(std::string(MARBLEBOT_SOURCE_DIR) + "/worlds/smallworld.yaml")),
        rooms(buildRoomGraph(world)),
        planner(makePathPlanner(world.grid, PlannerConfig{})) {}
  World world;
  RoomGraph rooms;
  std::unique_ptr<PathPlanner> planner;
};

TEST_F(SmallWorld, SearchesEveryRoomAndEnds) {
  Mission mission(rooms, *planner, MissionConfig{});
  const Trace run = drive(mission, world.robot_start, 20000);
  ASSERT_TRUE(mission.ended());
  EXPECT_EQ(mission.status().state, "done");
  EXPECT_EQ(mission.status().end_reason, "all_rooms_searched");
  auto searched = mission.status().rooms_searched;
  std::sort(searched.begin(), searched.end());
  EXPECT_EQ(searched, (std::vector<int>{1, 2}));
  // What the sensors really saw along the driven path covers each room.
  for (const RoomInfo& r : rooms.rooms()) {
    std::vector<int> cells;
    for (const Pixel& p : rooms.roomCells(r.label))
      cells.push_back(p.row * rooms.grid().width() + p.col);
    EXPECT_GE(mission.seen().coverage(cells), MissionConfig{}.search_target) << "room " << r.label;
  }
  EXPECT_TRUE(anyLine(run.log, "room order (nearest, no ROOM_PLAN): 1 2")) << run.log.front();
  EXPECT_TRUE(run.steps.back().goal.kind == GoalKind::kNone) << "stops at the end";
  // Every tick between the first and the end has a goal: reaching a viewpoint, or passing
  // one seen on the way, hands over to the next target in the same tick (control would stop
  // the robot on a tick without one).
  for (std::size_t k = 0; k + 1 < run.steps.size(); ++k) {
    const MissionStep& s = run.steps[k];
    if (s.status.state == "waiting") continue;
    ASSERT_NE(s.goal.kind, GoalKind::kNone) << "tick " << k << " (" << s.status.state << ")";
  }
}

// Without a ROOM_PLAN the rooms go nearest first by path length on the map, each from the
// room queued last, the start's room first. On fiveroom that chain is not the labels' order,
// so a search in list order would show.
TEST(MissionRoomOrder, NearestFirstChainsFromTheStartRoomByPathLength) {
  const World world = loadWorld(std::string(MARBLEBOT_SOURCE_DIR) + "/worlds/fiveroom.yaml");
  const RoomGraph rooms = buildRoomGraph(world);
  const auto planner = makePathPlanner(world.grid, PlannerConfig{});
  Mission mission(rooms, *planner, MissionConfig{});
  const Trace run = drive(
      mission, world.robot_start, 30, [](std::int64_t, const Pose2D&) {}, true);

  int current = startRoom(rooms, Vec2(world.robot_start.x, world.robot_start.y));
  ASSERT_NE(current, 0);
  std::vector<int> rest, expected{current};
  for (const RoomInfo& r : rooms.rooms())
    if (r.label != current) rest.push_back(r.label);
  while (!rest.empty()) {
    auto best = rest.begin();
    for (auto it = rest.begin(); it != rest.end(); ++it)
      if (rooms.pathLength(current, *it) < rooms.pathLength(current, *best)) best = it;
    current = *best;
    expected.push_back(current);
    rest.erase(best);
  }
  std::vector<int> by_label = expected;
  std::sort(by_label.begin(), by_label.end());
  ASSERT_NE(expected, by_label) << "fiveroom's nearest chain is its label order: no test";
  std::string text;
  for (int label : expected) text += (text.empty() ? "" : " ") + std::to_string(label);
  EXPECT_TRUE(anyLine(run.log, "room order (nearest, no ROOM_PLAN): " + text)) << text;
}

// The node casts the sensors' view as soon as the pose is in (lookAhead), before MARBLES
// and the step: the same mission, step for step, cell for cell. Every 7th tick the cast
// ahead is from another pose (a pose the step is not given): the step casts anew.
TEST_F(SmallWorld, LookingAheadChangesNothing) {
  const Vec2 marble(-2.0, -3.0);
  const auto run = [&](bool ahead, Mission& mission) {
    bool collected = false;
    return drive(mission, world.robot_start, 20000, [&](std::int64_t utime, const Pose2D& p) {
      if (ahead) {  // mostly the pose the step gets; some ticks another in one field only
        Pose2D q = p;
        std::int64_t t = utime;
        switch ((utime / kTick) % 9) {
          case 2:
            q.x += 0.5;
            break;
          case 4:
            q.y += 0.5;
            break;
          case 6:
            q.theta += 1.0;
            break;
          case 8:
            t += 1;
            break;
          default:
            break;
        }
        mission.lookAhead(t, q);
      }
      if (collected) return;
      if ((Vec2(p.x, p.y) - marble).norm() < 0.8) {
        collected = true;
        mission.onCollected(marble, 1);
      } else if (utime >= 10 * kTick) {
        mission.onMarbles(utime, {{7, marble}});
      }
    });
  };
  Mission plain(rooms, *planner, MissionConfig{}), looked(rooms, *planner, MissionConfig{});
  const Trace a = run(false, plain), b = run(true, looked);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (std::size_t k = 0; k < a.steps.size(); ++k) {
    ASSERT_EQ(a.steps[k].goal.position, b.steps[k].goal.position) << "tick " << k;
    ASSERT_EQ(a.steps[k].status.state, b.steps[k].status.state) << "tick " << k;
  }
  EXPECT_EQ(a.log, b.log);
  for (std::size_t i = 0; i < rooms.grid().cells().size(); ++i) {
    ASSERT_EQ(plain.seen().seen(static_cast<int>(i)), looked.seen().seen(static_cast<int>(i)))
        << "cell " << i;
  }
  EXPECT_GT(a.steps.size(), 50u);
}

// Copies of a mission share the rooms' viewpoints, computed once (the fuzz target copies
// one mission per input): a copy that finds them computed steps exactly as a mission that
// computes its own, room for room.
TEST_F(SmallWorld, ACopyUsesTheRoomViewsAlreadyComputedAndStepsAlike) {
  const Mission fresh(rooms, *planner, MissionConfig{});
  Mission first(fresh), second(fresh), alone(rooms, *planner, MissionConfig{});
  const Trace a = drive(first, world.robot_start, 20000);   // computes every room's views
  const Trace b = drive(second, world.robot_start, 20000);  // finds them computed
  const Trace c = drive(alone, world.robot_start, 20000);
  ASSERT_EQ(b.steps.size(), c.steps.size());
  for (std::size_t k = 0; k < b.steps.size(); ++k) {
    ASSERT_EQ(b.steps[k].goal.position, c.steps[k].goal.position) << "tick " << k;
    ASSERT_EQ(b.steps[k].status.state, c.steps[k].status.state) << "tick " << k;
  }
  EXPECT_EQ(a.log, c.log);
  EXPECT_EQ(b.log, c.log);
  // Each room its own views: the counts of candidates computed here, room by room.
  const cv::Mat clearance = clearanceMetres(rooms.grid());
  for (const int label : {1, 2}) {
    const RoomViews views = roomViews(rooms.grid(), clearance, label, rooms.roomCells(label),
                                      rooms.room(label)->interior, MissionConfig{}.viewpoints);
    const std::string line = "room " + std::to_string(label) + ": " +
                             std::to_string(views.candidates.size()) + " candidate viewpoints";
    EXPECT_TRUE(anyLine(b.log, line)) << line;
  }
  EXPECT_EQ(second.status().state, "done");
}

// A restarted planner (--resume): what perception's map already knows counts as seen.
TEST_F(SmallWorld, AResumedMissionTakesRoomsTheMapCoversAsSearched) {
  Mission fresh(rooms, *planner, MissionConfig{});
  const Trace first = drive(fresh, world.robot_start, 20000);
  Mission resumed(rooms, *planner, MissionConfig{});
  // Every free cell mapped: both rooms were covered before the restart.
  const double seen = resumed.resume([](const Vec2&) { return true; }, 1, 1);
  EXPECT_DOUBLE_EQ(seen, 1.0);
  EXPECT_EQ(resumed.status().marbles_collected, 1);
  const Trace run = drive(resumed, world.robot_start, 200);
  ASSERT_TRUE(resumed.ended());
  EXPECT_EQ(resumed.status().end_reason, "all_rooms_searched");
  EXPECT_TRUE(anyLine(run.log, "seen before its turn"));
  // Only the second of plan_wait (10 ticks) before it starts, and then nothing to search.
  EXPECT_LE(run.ticks, 12) << "the resumed mission drove the search again";
  EXPECT_LT(run.ticks, first.ticks);
  // Nothing mapped: the search is done again from the start.
  Mission blind(rooms, *planner, MissionConfig{});
  EXPECT_DOUBLE_EQ(blind.resume([](const Vec2&) { return false; }, 0, -1), 0.0);
  EXPECT_GT(drive(blind, world.robot_start, 20000).ticks, first.ticks / 2);
}

TEST_F(SmallWorld, WaitsForTheRoomPlanThenFollowsIt) {
  MissionConfig config;
  config.plan_wait = 5.0;
  Mission mission(rooms, *planner, config);
  EXPECT_EQ(mission.step(0, world.robot_start).status.state, "waiting");
  mission.setRoomPlan({2, 9, 1}, "test");
  const MissionStep s = mission.step(kTick, world.robot_start);
  EXPECT_TRUE(anyLine(s.log, "ROOM_PLAN names room 9, which the map does not have: skipped"));
  EXPECT_TRUE(anyLine(s.log, "room order (ROOM_PLAN test): 2 1"));
  EXPECT_EQ(s.status.current_room, 2);
}

// With no ROOM_PLAN the mission waits plan_wait of sim time, to the tick, then searches in
// its own order.
TEST_F(SmallWorld, WithoutARoomPlanItWaitsPlanWaitThenSearches) {
  MissionConfig config;
  config.plan_wait = 5.0;
  Mission mission(rooms, *planner, config);
  for (std::int64_t k = 0; k < 50; ++k) {
    ASSERT_EQ(mission.step(k * kTick, world.robot_start).status.state, "waiting") << k;
  }
  const MissionStep s = mission.step(50 * kTick, world.robot_start);  // 5.0 s
  EXPECT_NE(s.status.state, "waiting");
  EXPECT_GT(s.status.current_room, 0);
}

TEST_F(SmallWorld, DivertsToASeenMarbleCollectsItAndResumes) {
  Mission mission(rooms, *planner, MissionConfig{});
  const Vec2 marble(-2.0, -3.0);  // in the west room, clear of the walls
  bool collected = false;
  int marble_goals = 0;
  const Trace run =
      drive(mission, world.robot_start, 20000, [&](std::int64_t utime, const Pose2D& p) {
        if (collected) return;
        if ((Vec2(p.x, p.y) - marble).norm() < 0.8) {  // touched
          collected = true;
          mission.onCollected(marble, 1);
          return;
        }
        if (utime >= 10 * kTick) mission.onMarbles(utime, {{7, marble}});
      });
  for (const MissionStep& s : run.steps) {
    if (s.goal.kind == GoalKind::kMarble) {
      ++marble_goals;
      EXPECT_EQ(s.goal.target_id, 7);
      EXPECT_EQ(s.status.state, "collecting");
    }
  }
  EXPECT_TRUE(collected);
  EXPECT_GT(marble_goals, 0) << "the last stretch is a KIND_MARBLE goal";
  EXPECT_EQ(mission.status().marbles_collected, 1);
  EXPECT_TRUE(anyLine(run.log, "marble collected at (-2.00, -3.00) (marble 7), 1 remaining"));
  EXPECT_EQ(mission.status().state, "done");
  EXPECT_EQ(mission.status().rooms_searched.size(), 2u) << "the search went on after the marble";
}

// A marble in sight comes first: the step that first sees it drops the room's waypoint the
// robot was following and heads for the marble. Sighted on the sixth tick of the search.
TEST_F(SmallWorld, AMarbleInSightReplacesTheWaypointAtOnce) {
  Mission mission(rooms, *planner, MissionConfig{});
  const Vec2 marble(-2.0, -3.0);
  int searching = 0;
  std::size_t sighted_at = 0;  // the index of the first step that saw it
  const Trace run = drive(mission, world.robot_start, 200, [&](std::int64_t utime, const Pose2D&) {
    if (sighted_at == 0 && mission.status().state == "searching" && ++searching > 5)
      sighted_at = static_cast<std::size_t>(utime / kTick);
    if (sighted_at > 0) mission.onMarbles(utime, {{7, marble}});
  });
  ASSERT_GT(sighted_at, 0u);
  ASSERT_GT(run.steps.size(), sighted_at);
  const MissionStep& before = run.steps[sighted_at - 1];
  EXPECT_EQ(before.status.state, "searching");
  EXPECT_EQ(before.goal.kind, GoalKind::kWaypoint);
  EXPECT_EQ(run.steps[sighted_at].status.state, "collecting");
}

TEST_F(SmallWorld, AMarbleTheRobotStandsOnIsAPhantomGivenUpAtOnce) {
  // Fusion keeps reporting a marble where there is none: the robot drives onto the spot
  // and nothing is collected. It is given up there, not after the replans of a stuck
  // approach, and the search goes on to the end.
  Mission mission(rooms, *planner, MissionConfig{});
  const Vec2 phantom(-2.0, -3.0);
  const Trace run =
      drive(mission, world.robot_start, 20000, [&](std::int64_t utime, const Pose2D&) {
        if (utime >= 10 * kTick) mission.onMarbles(utime, {{7, phantom}});
      });
  EXPECT_TRUE(anyLine(run.log,
                      "marble 7 at (-2.00, -3.00): the robot stands on it and nothing "
                      "was collected: not a marble, given up"));
  EXPECT_FALSE(anyLine(run.log, "marble 7: no progress"));
  EXPECT_EQ(mission.status().state, "done");
  EXPECT_EQ(mission.status().rooms_searched.size(), 2u);
}

TEST_F(SmallWorld, ACandidateIsApproachedButDrivenIntoOnlyOnceConfirmed) {
  // MARBLES carries marble 7 as a candidate (one sensor) until the robot is within 3 m of
  // it, then as confirmed (both sensors): no KIND_MARBLE goal before, and it is collected.
  Mission mission(rooms, *planner, MissionConfig{});
  const Vec2 marble(-2.0, -3.0);
  bool collected = false, confirmed = false;
  int marble_goals_unconfirmed = 0, marble_goals = 0, approaching = 0;
  const Trace run =
      drive(mission, world.robot_start, 20000, [&](std::int64_t utime, const Pose2D& p) {
        if (collected) return;
        const double d = (Vec2(p.x, p.y) - marble).norm();
        if (d < 0.8) {
          collected = true;
          mission.onCollected(marble, 1);
          return;
        }
        confirmed |= d < 3.0;
        if (utime >= 10 * kTick) mission.onMarbles(utime, {{7, marble, confirmed}});
      });
  bool was_confirmed = false;
  for (const MissionStep& s : run.steps) {
    was_confirmed |= anyLine(s.log, "marble 7 confirmed");  // before this step's goal
    const bool marble_goal = s.goal.kind == GoalKind::kMarble;
    approaching += s.status.state == "collecting";
    marble_goals += marble_goal;
    if (marble_goal && !was_confirmed) ++marble_goals_unconfirmed;
  }
  EXPECT_TRUE(anyLine(run.log, "marble 7 seen at (-2.00, -3.00) (a candidate)"));
  EXPECT_TRUE(anyLine(run.log, "marble 7 confirmed"));
  EXPECT_GT(approaching, 10) << "the mission heads for a candidate";
  EXPECT_EQ(marble_goals_unconfirmed, 0) << "no KIND_MARBLE goal for a candidate";
  EXPECT_GT(marble_goals, 0);
  EXPECT_TRUE(collected);
}

TEST_F(SmallWorld, ACandidateThatLeavesMarblesIsForgottenAndTheSearchGoesOn) {
  // A lidar arc refuted by the camera: perception stops publishing it; the mission forgets it
  // after marble_forget and searches every room.
  Mission mission(rooms, *planner, MissionConfig{});
  const Vec2 phantom(-2.0, -3.0);
  const Trace run =
      drive(mission, world.robot_start, 20000, [&](std::int64_t utime, const Pose2D&) {
        if (utime >= 10 * kTick && utime < 30 * kTick)
          mission.onMarbles(utime, {{9, phantom, false}});
      });
  EXPECT_TRUE(anyLine(run.log, "marble 9 at (-2.00, -3.00) left MARBLES: forgotten"));
  // Forgotten as soon as it has been missing for marble_forget (2 s: the tick after 2 s
  // past its last sighting at tick 29), not later by some other way.
  int forgotten_at = -1;
  for (std::size_t k = 0; k < run.steps.size() && forgotten_at < 0; ++k) {
    if (anyLine(run.steps[k].log, "left MARBLES: forgotten")) forgotten_at = static_cast<int>(k);
  }
  EXPECT_EQ(forgotten_at, 29 + 21);
  for (const MissionStep& s : run.steps) EXPECT_NE(s.goal.kind, GoalKind::kMarble);
  EXPECT_EQ(mission.status().state, "done");
  EXPECT_EQ(mission.status().rooms_searched.size(), 2u);
}

// A world with no marbles at all: the simulator's first count (0 collected, 0 remaining)
// ends the mission, as a last collection would.
// A collection marks the marble it was near, whatever its id (0 is an id like any other):
// still in MARBLES for a tick or two after (fusion lags), it is not chased again.
TEST_F(SmallWorld, ACollectedMarbleIsNotChasedAgainWhileMarblesStillHasIt) {
  Mission mission(rooms, *planner, MissionConfig{});
  const Vec2 marble(-2.0, -3.0);
  for (int k = 0; k < 20; ++k) {
    mission.onMarbles(k * kTick, {{0, marble}});
    mission.step(k * kTick, world.robot_start);
  }
  ASSERT_EQ(mission.status().state, "collecting");
  mission.onCollected(marble, 3);
  mission.onMarbles(20 * kTick, {{0, marble}});
  const MissionStep s = mission.step(20 * kTick, world.robot_start);
  EXPECT_TRUE(anyLine(s.log, "marble collected at (-2.00, -3.00) (marble 0), 3 remaining"));
  EXPECT_EQ(s.status.state, "searching");
  EXPECT_NE(s.goal.target_id, 0);
}

TEST_F(SmallWorld, AWorldWithoutMarblesEndsOnTheSimulatorsFirstCount) {
  Mission mission(rooms, *planner, MissionConfig{});
  mission.step(0, world.robot_start);
  mission.onSimCount(0, 0);
  EXPECT_TRUE(mission.ended());
  EXPECT_EQ(mission.status().end_reason, "all_collected");
  EXPECT_EQ(mission.status().marbles_collected, 0);
}

// A sighting with either coordinate not finite is no position: ignored, not chased.
TEST_F(SmallWorld, ASightingWithACoordinateNotFiniteIsIgnored) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Vec2& bad : {Vec2(-2.0, nan), Vec2(nan, -3.0), Vec2(-2.0, HUGE_VAL)}) {
    Mission mission(rooms, *planner, MissionConfig{});
    const Trace run =
        drive(mission, world.robot_start, 300, [&](std::int64_t utime, const Pose2D&) {
          mission.onMarbles(utime, {{7, bad}});
        });
    EXPECT_FALSE(anyLine(run.log, "marble 7")) << bad.transpose();
    for (const MissionStep& s : run.steps) ASSERT_NE(s.status.state, "collecting");
  }
}

// A marble whose approach got stuck is not proof it cannot be reached: it is left for
// marble_retry seconds, during which the search goes on, and then tried again; the second
// stuck approach gives it up. The robot never moves, so every approach gets stuck.
TEST_F(SmallWorld, AStuckMarbleIsLeftForTheRetryTimeThenTriedAgain) {
  MissionConfig config;
  config.blocked_time = 1.0;
  config.max_replans = 1;
  config.marble_retry = 8.0;
  Mission mission(rooms, *planner, config);
  const Vec2 marble(-2.0, -3.0);
  const Trace run = drive(
      mission, world.robot_start, 100000,
      [&](std::int64_t utime, const Pose2D&) {
        mission.onMarbles(utime, {{7, marble}});
      },
      true);
  std::optional<std::size_t> left, retried, given_up;
  for (std::size_t k = 0; k < run.steps.size(); ++k) {
    const MissionStep& s = run.steps[k];
    if (!left && anyLine(s.log, "marble 7: no progress for 1.0 s after 1 replans: left for 8 s"))
      left = k;
    if (left && !retried && k > *left && s.status.state == "collecting") retried = k;
    if (!given_up && anyLine(s.log, "marble 7: no progress for 1.0 s after 1 replans: given up"))
      given_up = k;
  }
  ASSERT_TRUE(left.has_value());
  ASSERT_TRUE(retried.has_value()) << "tried again";
  ASSERT_TRUE(given_up.has_value());
  // Chased again on the first tick of the retry time's end, and searched meanwhile.
  EXPECT_EQ((*retried - *left) * kTick, micros(8.0));
  EXPECT_EQ(run.steps[*left + 1].status.state, "searching");
  EXPECT_GT(*given_up, *retried);
}

// A room no viewpoint adds enough to (min_gain beyond any) is searched as far as it can
// be, not given up: only a room whose viewpoints were all out of reach is given up.
TEST_F(SmallWorld, ARoomNoViewpointAddsToIsSearchedNotGivenUp) {
  MissionConfig config;
  config.min_gain = 1.5;  // no viewpoint sees more than the whole room
  Mission mission(rooms, *planner, config);
  const Trace run = drive(mission, world.robot_start, 2000);
  ASSERT_TRUE(mission.ended());
  EXPECT_TRUE(mission.status().rooms_given_up.empty());
  EXPECT_EQ(mission.status().rooms_searched.size(), 2u);
  EXPECT_TRUE(anyLine(run.log, "(no viewpoint adds more)"));
}

TEST_F(SmallWorld, EndsWhenTheSimulatorReportsNoneRemaining) {
  Mission mission(rooms, *planner, MissionConfig{});
  mission.step(0, world.robot_start);
  mission.onCollected(Vec2(0, 0), 0);
  const MissionStep s = mission.step(kTick, world.robot_start);
  EXPECT_TRUE(s.ended);
  EXPECT_EQ(s.status.state, "done");
  EXPECT_EQ(s.status.end_reason, "all_collected");
  EXPECT_EQ(s.goal.kind, GoalKind::kNone);
}

// MARBLE_EVENT goes out once over UDP. When the last one is lost, the simulator's last
// SIM_STATUS (0 remaining) ends the mission all the same, at once: the run ends with it.
TEST_F(SmallWorld, TheSimulatorsCountEndsAMissionWhoseLastEventWasLost) {
  Mission mission(rooms, *planner, MissionConfig{});
  mission.step(0, world.robot_start);
  mission.onCollected(Vec2(-2.0, -3.0), 1);
  mission.onSimCount(1, 1);  // the 1 Hz status: nothing new
  EXPECT_FALSE(mission.ended());
  EXPECT_TRUE(mission.takeLog().size() == 1u) << "only the collection is logged";
  mission.onSimCount(2, 0);
  EXPECT_TRUE(mission.ended());
  EXPECT_EQ(mission.status().state, "done");
  EXPECT_EQ(mission.status().end_reason, "all_collected");
  EXPECT_EQ(mission.status().marbles_collected, 2);
  EXPECT_TRUE(anyLine(mission.takeLog(), "1 of them not heard on MARBLE_EVENT"));
}

// Whatever order the count and the events come in, each collection counts once: an event
// the count already has adds nothing, and one that follows lost events counts them too.
TEST_F(SmallWorld, EachCollectionCountsOnceWhateverCarriesIt) {
  Mission mission(rooms, *planner, MissionConfig{});
  mission.step(0, world.robot_start);
  mission.onCollected(Vec2(-2.0, -3.0), 4);  // 5 in the world
  EXPECT_EQ(mission.status().marbles_collected, 1);
  mission.onSimCount(2, 3);  // the second's event not in yet
  mission.onCollected(Vec2(2.0, 3.0), 3);
  EXPECT_EQ(mission.status().marbles_collected, 2);
  mission.onCollected(Vec2(2.0, -3.0), 1);  // the event with 2 remaining was lost
  EXPECT_EQ(mission.status().marbles_collected, 4);
  mission.onSimCount(4, 1);
  EXPECT_EQ(mission.status().marbles_collected, 4);
  EXPECT_FALSE(mission.ended());
  mission.onCollected(Vec2(-2.0, 3.0), 0);
  EXPECT_EQ(mission.status().marbles_collected, 5);
  EXPECT_EQ(mission.status().state, "done");
}

// A collection far from every marble the mission knows (a marble it never saw, pushed into
// the robot's way) is logged as such and marks none of them collected: the known one is
// still chased.
TEST_F(SmallWorld, ACollectionFarFromEveryKnownMarbleMarksNoneOfThem) {
  Mission mission(rooms, *planner, MissionConfig{});
  const Vec2 known(-2.0, -3.0), elsewhere(2.0, 3.0);
  bool chased = false;
  const Trace run = drive(mission, world.robot_start, 400, [&](std::int64_t utime, const Pose2D&) {
    if (utime >= 10 * kTick) mission.onMarbles(utime, {{1, known, true}});
    if (utime == 12 * kTick) mission.onCollected(elsewhere, 4);
  });
  for (const MissionStep& s : run.steps)
    chased = chased || (s.goal.kind == GoalKind::kMarble && s.goal.target_id == 1);
  EXPECT_TRUE(anyLine(run.log, "marble collected at (2.00, 3.00) (not one it had seen)"));
  EXPECT_FALSE(anyLine(run.log, "(marble 1)"));
  EXPECT_TRUE(chased) << "marble 1 is still to be collected";
}

TEST_F(SmallWorld, AMarbleInAWallIsGivenUpWithALogLineAndTheMissionMovesOn) {
  Mission mission(rooms, *planner, MissionConfig{});
  // A false detection inside the outer wall (smallworld spans x -7..7).
  const Vec2 in_wall(-6.95, 0.0);
  ASSERT_FALSE(world.isFree(in_wall));
  bool said_unreachable = false;
  const Trace run =
      drive(mission, world.robot_start, 20000, [&](std::int64_t utime, const Pose2D&) {
        // Fusion goes on publishing it for a few ticks.
        if (utime >= 5 * kTick && utime <= 9 * kTick) mission.onMarbles(utime, {{3, in_wall}});
      });
  for (const MissionStep& s : run.steps) said_unreachable |= s.status.state == "unreachable";
  EXPECT_TRUE(said_unreachable) << "MISSION says so";
  // On the very tick of the sighting, not only later (a viewpoint given up says it too),
  // and once: the sightings after it are of a marble already given up.
  ASSERT_GT(run.steps.size(), 9u);
  EXPECT_EQ(run.steps[5].status.state, "unreachable") << "the tick of the sighting";
  EXPECT_NE(run.steps[4].status.state, "unreachable") << "and not before it";
  for (int k = 6; k <= 9; ++k) EXPECT_NE(run.steps[k].status.state, "unreachable") << k;
  EXPECT_EQ(std::count_if(run.log.begin(), run.log.end(),
                          [](const std::string& line) {
                            return line.find(
                                       "marble 3 at (-6.95, 0.00) not chased: too close to "
                                       "a wall") != std::string::npos;
                          }),
            1)
      << "one log line names it";
  EXPECT_EQ(mission.status().state, "done") << "and the mission moves on";
  EXPECT_EQ(mission.status().rooms_searched.size(), 2u);
}

// MISSION's distance is the length of the path the robot's poses drew, tick by tick.
TEST_F(SmallWorld, TheDistanceIsTheLengthOfThePosesPath) {
  Mission mission(rooms, *planner, MissionConfig{});
  double travelled = 0.0;
  std::optional<Vec2> last;
  int checked = 0;
  drive(mission, world.robot_start, 3000, [&](std::int64_t, const Pose2D& pose) {
    const Vec2 at(pose.x, pose.y);
    EXPECT_NEAR(mission.status().distance, travelled, 1e-9) << "before this step";
    if (last) travelled += (at - *last).norm();
    last = at;
    ++checked;
  });
  EXPECT_GT(travelled, 5.0);  // the whole mission: 73 ticks, 6.2 m
  EXPECT_GT(checked, 50);
}

// A viewpoint counts as reached within viewpoint_tolerance (0.6 m) of it, though the
// approach aims for half that: on bigworld the robot, put 0.45 m short of the first viewpoint it
// comes near (on the last leg of the approach, facing back so that the viewpoint's far side stays
// unseen), moves on to another goal at once; put 0.75 m short, it still heads for the viewpoint.
TEST(MissionViewpoints, AViewpointIsReachedWithinItsTolerance) {
  const World world = loadWorld(std::string(MARBLEBOT_SOURCE_DIR) + "/worlds/bigworld.yaml");
  const RoomGraph rooms = buildRoomGraph(world);
  const auto planner = makePathPlanner(world.grid, PlannerConfig{});
  MissionConfig config;
  config.min_gain = 0.0;  // a viewpoint with anything left unseen stays worth reaching
  const double final_tolerance = 0.5 * config.viewpoint_tolerance;
  // Drives until 0.75–0.85 m from a viewpoint on its final approach; then steps once from
  // `short_by` short of it. Returns that step's goal, and the viewpoint.
  auto goalFrom = [&](double short_by) -> std::pair<MissionGoal, Vec2> {
    Mission mission(rooms, *planner, config);
    Pose2D pose = world.robot_start;
    for (int k = 0; k < 2000; ++k) {
      const MissionStep s = mission.step(k * kTick, pose);
      const Vec2 robot(pose.x, pose.y), d = s.goal.position - robot;
      const bool final_approach =
          s.goal.kind == GoalKind::kWaypoint && s.goal.tolerance == final_tolerance;
      if (final_approach && d.norm() <= 0.85) {
        const Vec2 back = -d.normalized(), at = s.goal.position + short_by * back;
        const Pose2D put{at.x(), at.y(), std::atan2(back.y(), back.x())};
        const MissionStep after = mission.step((k + 1) * kTick, put);
        return {after.goal, s.goal.position};
      }
      if (d.norm() > 1e-9) {
        const Vec2 next = robot + std::min(0.1, d.norm()) * d.normalized();
        pose = {next.x(), next.y(), std::atan2(d.y(), d.x())};
      }
    }
    ADD_FAILURE() << "no final approach to a viewpoint";
    return {};
  };
  const auto [far_goal, viewpoint] = goalFrom(0.75);
  EXPECT_LT((far_goal.position - viewpoint).norm(), 1e-9) << "0.75 m short: still heading there";
  const auto [near_goal, same_viewpoint] = goalFrom(0.45);
  ASSERT_LT((same_viewpoint - viewpoint).norm(), 1e-9);
  EXPECT_GT((near_goal.position - viewpoint).norm(), 0.1) << "0.45 m short: reached";
}

TEST_F(SmallWorld, TheTimeBudgetEndsTheMissionAsFailed) {
  MissionConfig config;
  config.time_budget = 5.0;
  Mission mission(rooms, *planner, config);
  drive(mission, world.robot_start, 1000);
  EXPECT_EQ(mission.status().state, "failed");
  EXPECT_EQ(mission.status().end_reason, "time_budget");
}

TEST_F(SmallWorld, ARobotThatNeverMovesEndsTheMissionInsteadOfLooping) {
  MissionConfig config;
  config.blocked_time = 1.0;
  config.max_replans = 1;
  Mission mission(rooms, *planner, config);
  const Trace run = drive(
      mission, world.robot_start, 100000, [](std::int64_t, const Pose2D&) {}, true);
  ASSERT_TRUE(mission.ended()) << "after " << run.ticks << " ticks";
  EXPECT_EQ(mission.status().end_reason, "all_rooms_searched");
  EXPECT_TRUE(anyLine(run.log, "no progress for 1.0 s: replanning"));
  EXPECT_TRUE(anyLine(run.log, "after 1 replans: given up"));
}

TEST(MissionRooms, AMarbleSeenThroughASlotTooNarrowIsGivenUpAndTheMissionMovesOn) {
  // 20 × 10 m; a wall at x = 10 with a 0.4 m slot at y = 5: room 2 is in view through it,
  // but the robot (radius 0.35 m) cannot pass.
  const GridMap grid = boxMap(20.0, 10.0, {{9.8, 0.0, 10.2, 4.8}, {9.8, 5.2, 10.2, 10.0}});
  const RoomGraph rooms = buildRoomGraph(grid, splitLabels(grid, 10.0), RoomSource::kLabelImage);
  const auto planner = makePathPlanner(grid, PlannerConfig{});
  Mission mission(rooms, *planner, MissionConfig{});
  bool said_unreachable = false;
  const Trace run =
      drive(mission, Pose2D{3.0, 5.0, 0.0}, 20000, [&](std::int64_t utime, const Pose2D&) {
        if (utime == 2 * kTick) mission.onMarbles(utime, {{5, Vec2(13.0, 5.0)}});
      });
  for (const MissionStep& s : run.steps) said_unreachable |= s.status.state == "unreachable";
  ASSERT_TRUE(mission.ended());
  EXPECT_TRUE(said_unreachable);
  EXPECT_TRUE(anyLine(run.log, "marble 5 at (13.00, 5.00): unreachable")) << "names it";
  EXPECT_EQ(mission.status().state, "done");
  EXPECT_EQ(mission.status().rooms_given_up, (std::vector<int>{2}));
}

TEST(MissionRooms, ASealedRoomIsGivenUpAndTheRestIsSearched) {
  // 20 × 10 m; a wall at x = 10 with no doorway: room 2 cannot be reached from room 1.
  const GridMap grid = boxMap(20.0, 10.0, {{9.8, 0.0, 10.2, 10.0}});
  const RoomGraph rooms = buildRoomGraph(grid, splitLabels(grid, 10.0), RoomSource::kLabelImage);
  const auto planner = makePathPlanner(grid, PlannerConfig{});
  MissionConfig config;
  config.fallback_order = RoomOrder::kFixed;
  Mission mission(rooms, *planner, config);
  const Trace run = drive(mission, Pose2D{3.0, 5.0, 0.0}, 20000);
  ASSERT_TRUE(mission.ended());
  EXPECT_EQ(mission.status().state, "done");
  EXPECT_EQ(mission.status().rooms_searched, (std::vector<int>{1}));
  EXPECT_EQ(mission.status().rooms_given_up, (std::vector<int>{2}));
  EXPECT_TRUE(anyLine(run.log, "room 2 given up: no viewpoint reachable"));
  EXPECT_TRUE(anyLine(run.log, "of room 2 at (")) << "each unreachable viewpoint is named";
}

TEST(MissionRooms, AMapWithoutRoomsEndsTheSearchAtOnceWithAnEmptyOrder) {
  // A label image without a single room: the start is in no room and nothing is queued
  // (not a room 0, which is no room).
  const GridMap grid = boxMap(10.0, 10.0, {});
  const cv::Mat labels(grid.height(), grid.width(), CV_32S, cv::Scalar(0));
  const RoomGraph rooms = buildRoomGraph(grid, labels, RoomSource::kLabelImage);
  const auto planner = makePathPlanner(grid, PlannerConfig{});
  Mission mission(rooms, *planner, MissionConfig{});
  const Trace run = drive(mission, Pose2D{5.0, 5.0, 0.0}, 2000);
  ASSERT_TRUE(mission.ended());
  EXPECT_TRUE(mission.status().rooms_searched.empty());
  EXPECT_EQ(mission.status().state, "done");
  EXPECT_TRUE(std::find(run.log.begin(), run.log.end(), "room order (nearest, no ROOM_PLAN): ") !=
              run.log.end());
}

}  // namespace
}  // namespace marblebot::planning
