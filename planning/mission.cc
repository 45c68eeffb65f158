#include "planning/mission.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "common/clearance.h"

namespace marblebot::planning {
namespace {

constexpr double kMicro = 1e-6;

std::int64_t micros(double seconds) {
  return static_cast<std::int64_t>(std::llround(seconds * 1e6));
}

std::string fmt(double value, int decimals = 1) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(decimals);
  s << value;
  return s.str();
}

std::string at(const Vec2& p) { return "(" + fmt(p.x(), 2) + ", " + fmt(p.y(), 2) + ")"; }

}  // namespace

const char* roomOrderName(RoomOrder order) {
  return order == RoomOrder::kFixed ? "fixed" : "nearest";
}

Mission::Mission(const RoomGraph& rooms, const PathPlanner& planner, MissionConfig config)
    : rooms_(rooms),
      planner_(planner),
      config_(std::move(config)),
      clearance_(clearanceMetres(rooms.grid())),
      seen_(rooms.grid()) {}

void Mission::setRoomPlan(const std::vector<int>& order, const std::string& policy) {
  if (phase_ != Phase::kWaiting) {
    log("ROOM_PLAN (" + policy + ") came after the search began: ignored");
    return;
  }
  room_plan_ = order;
  plan_policy_ = policy;
}

void Mission::onMarbles(std::int64_t utime, const std::vector<MarbleSighting>& marbles) {
  for (const MarbleSighting& m : marbles) {
    if (!std::isfinite(m.position.x()) || !std::isfinite(m.position.y())) continue;
    auto it = marbles_.find(m.id);
    if (it == marbles_.end()) {
      Marble fresh{m.position, utime, MarbleState::kPending, m.confirmed};
      for (const Vec2& g : given_up_marbles_) {
        if ((g - m.position).norm() < config_.marble_match) fresh.state = MarbleState::kGivenUp;
      }
      it = marbles_.emplace(m.id, fresh).first;
      if (fresh.state == MarbleState::kPending) {
        log("marble " + std::to_string(m.id) + " seen at " + at(m.position) +
            (m.confirmed ? "" : " (a candidate)"));
      }
    }
    Marble& marble = it->second;
    marble.last_seen = utime;
    if (m.confirmed && !marble.confirmed) log("marble " + std::to_string(m.id) + " confirmed");
    marble.confirmed = m.confirmed;
    if (marble.state != MarbleState::kPending) continue;
    marble.position = m.position;
    if (marble.flagged) continue;
    const std::string why = implausible(m.position);
    if (!why.empty()) {
      marble.flagged = true;
      unreachable_this_tick_ = true;
      log("marble " + std::to_string(m.id) + " at " + at(m.position) + " not chased: " + why);
    }
  }
}

void Mission::onCollected(const Vec2& position, int remaining) {
  status_.marbles_collected += remaining_ < 0 ? 1 : std::max(0, remaining_ - remaining);
  int best = -1;
  double best_d = config_.marble_match;
  for (const auto& [id, m] : marbles_) {
    const double d = (m.position - position).norm();
    if (m.state != MarbleState::kCollected && d < best_d) best = id, best_d = d;
  }
  if (best >= 0) marbles_[best].state = MarbleState::kCollected;
  log("marble collected at " + at(position) +
      (best >= 0 ? " (marble " + std::to_string(best) + ")" : " (not one it had seen)") + ", " +
      std::to_string(remaining) + " remaining");
  // At once: the simulator ends the run with the last marble, there may be no next tick.
  noteRemaining(remaining);
}

void Mission::onSimCount(int collected, int remaining) {
  if (collected < 0 || remaining < 0) return;
  if (collected > status_.marbles_collected) {
    log("the simulator counts " + std::to_string(collected) + " marbles collected, " +
        std::to_string(collected - status_.marbles_collected) +
        " of them not heard on MARBLE_EVENT; " + std::to_string(remaining) + " remaining");
    status_.marbles_collected = collected;
  }
  noteRemaining(remaining);
}

void Mission::noteRemaining(int remaining) {
  if (remaining_ < 0 || remaining < remaining_) remaining_ = remaining;  // counts only fall
  if (remaining_ == 0 && !ended()) end(Phase::kDone, "all_collected");
}

std::string Mission::implausible(const Vec2& marble) const {
  if (planner_.clearance(marble) < config_.marble_min_clearance) {
    return "too close to a wall for a marble (clearance " + fmt(planner_.clearance(marble), 2) +
           " m)";
  }
  return "";
}

void Mission::updateMarbles(std::int64_t utime) {
  for (auto it = marbles_.begin(); it != marbles_.end();) {
    const bool stale = it->second.state == MarbleState::kPending &&
                       utime - it->second.last_seen > micros(config_.marble_forget);
    if (stale) {
      log("marble " + std::to_string(it->first) + " at " + at(it->second.position) +
          " left MARBLES: forgotten");
      it = marbles_.erase(it);
    } else {
      ++it;
    }
  }
}

std::optional<int> Mission::nearestPendingMarble(const Vec2& robot) const {
  std::optional<int> best;
  double best_d = std::numeric_limits<double>::infinity();
  for (const auto& [id, m] : marbles_) {
    if (m.state != MarbleState::kPending || !implausible(m.position).empty()) continue;
    if (now_utime_ < m.retry_utime) continue;
    // Confirmed marbles before candidates, nearest first within each.
    const double d = (m.position - robot).norm() + (m.confirmed ? 0.0 : 1e6);
    if (d < best_d) best = id, best_d = d;
  }
  return best;
}

void Mission::buildRoomQueue(const Vec2& robot) {
  room_queue_.clear();
  std::vector<int> order;
  auto queued = [&](int label) {
    return std::find(order.begin(), order.end(), label) != order.end();
  };
  if (room_plan_) {
    for (int label : *room_plan_) {
      if (!rooms_.room(label)) {
        log("ROOM_PLAN names room " + std::to_string(label) +
            ", which the map does not have: skipped");
      } else if (!queued(label)) {
        order.push_back(label);
      }
    }
  }
  std::vector<int> rest;
  for (const RoomInfo& r : rooms_.rooms()) {
    if (!queued(r.label)) rest.push_back(r.label);
  }
  if (!room_plan_ && config_.fallback_order == RoomOrder::kFixed) {
    order = rest;
  } else {
    // Nearest first by path length on the map, from the last room queued (else the start).
    int current = order.empty() ? startRoom(rooms_, robot) : order.back();
    if (order.empty() && current != 0) {
      order.push_back(current);
      rest.erase(std::find(rest.begin(), rest.end(), current));
    }
    while (!rest.empty()) {
      auto best = rest.begin();
      for (auto it = rest.begin(); it != rest.end(); ++it) {
        if (current != 0 && rooms_.pathLength(current, *it) < rooms_.pathLength(current, *best)) {
          best = it;
        }
      }
      current = *best;
      order.push_back(current);
      rest.erase(best);
    }
  }
  room_queue_.assign(order.begin(), order.end());
  std::string text;
  for (int label : order) text += (text.empty() ? "" : " ") + std::to_string(label);
  log("room order (" +
      (room_plan_ ? "ROOM_PLAN " + plan_policy_
                  : std::string(roomOrderName(config_.fallback_order)) + ", no ROOM_PLAN") +
      "): " + text);
}

void Mission::enterRoom(int label) {
  std::shared_ptr<const RoomViews>& cached = (*view_cache_)[label];
  if (!cached) {
    const RoomInfo* room = rooms_.room(label);
    cached = std::make_shared<const RoomViews>(roomViews(rooms_.grid(), clearance_, label,
                                                         rooms_.roomCells(label), room->interior,
                                                         config_.viewpoints));
  }
  views_ = cached;
  views_used_.assign(views_->candidates.size(), false);
  views_done_ = 0;
  views_failed_ = 0;
  status_.current_room = label;
  log("room " + std::to_string(label) + ": " + std::to_string(views_->candidates.size()) +
      " candidate viewpoints, " + fmt(100.0 * seen_.coverage(views_->cells)) + " % seen so far");
}

void Mission::finishRoom(const std::string& why) {
  const int label = views_->label;
  const double coverage = seen_.coverage(views_->cells);
  // A room none of whose viewpoints could be reached, and not seen from outside, was not
  // searched: it is given up.
  const bool given_up = views_done_ == 0 && views_failed_ > 0 && coverage < config_.search_target;
  if (given_up) {
    status_.rooms_given_up.push_back(label);
    unreachable_this_tick_ = true;
    log("room " + std::to_string(label) + " given up: no viewpoint reachable (" +
        fmt(100.0 * coverage) + " % seen)");
  } else {
    status_.rooms_searched.push_back(label);
    log("room " + std::to_string(label) + " searched: " + fmt(100.0 * coverage) + " % of its " +
        std::to_string(views_->cells.size()) + " free cells seen (" + why + ")");
  }
  views_.reset();
}

bool Mission::plan(const Vec2& robot, std::int64_t utime, const std::string& what) {
  const Path path = planner_.plan(robot, target_->position);
  if (!path.ok()) {
    log(what + " at " + at(target_->position) + ": " + planStatusName(path.status) + " (" +
        path.reason + "): given up");
    return false;
  }
  target_->follower.emplace(path.points, config_.follow,
                            [this](const Vec2& p) { return planner_.clearance(p); });
  target_->best_remaining = path.length;
  target_->progress_utime = utime;
  new_path_ = path.points;
  return true;
}

std::string Mission::targetName() const {
  if (target_->kind == GoalKind::kMarble) return "marble " + std::to_string(target_->id);
  return "viewpoint " + std::to_string(target_->id) + " of room " +
         std::to_string(status_.current_room);
}

void Mission::giveUpTarget() {
  unreachable_this_tick_ = true;
  if (target_->kind == GoalKind::kMarble) {
    auto it = marbles_.find(target_->id);
    if (it != marbles_.end()) {
      it->second.state = MarbleState::kGivenUp;
      given_up_marbles_.push_back(it->second.position);
    }
  } else {
    ++views_failed_;
  }
  target_.reset();
}

bool Mission::startTarget(Target target, const Vec2& robot, std::int64_t utime) {
  target_ = std::move(target);
  if (plan(robot, utime, targetName())) return true;
  giveUpTarget();
  return false;
}

bool Mission::nextViewpoint(const Vec2& robot, std::int64_t utime) {
  while (true) {
    if (!views_) {
      if (room_queue_.empty()) return false;
      const int label = room_queue_.front();
      room_queue_.pop_front();
      enterRoom(label);
      if (seen_.coverage(views_->cells) >= config_.search_target) {
        finishRoom("seen before its turn");
        continue;
      }
    }
    if (seen_.coverage(views_->cells) >= config_.search_target) {
      finishRoom("target coverage reached");
      continue;
    }
    const int best = nextViewpointIndex(*views_, views_used_, seen_, robot, minGainCells());
    if (best < 0) {
      finishRoom("no viewpoint adds more");
      continue;
    }
    views_used_[static_cast<std::size_t>(best)] = true;
    Target t;
    t.kind = GoalKind::kWaypoint;
    t.position = views_->candidates[static_cast<std::size_t>(best)].position;
    t.id = best;
    if (startTarget(std::move(t), robot, utime)) return true;
  }
}

bool Mission::chooseTarget(const Vec2& robot, std::int64_t utime) {
  while (auto id = nearestPendingMarble(robot)) {
    Target t;
    t.kind = GoalKind::kMarble;
    t.position = marbles_[*id].position;
    t.id = *id;
    if (startTarget(std::move(t), robot, utime)) {
      phase_ = Phase::kCollecting;
      return true;
    }
  }
  phase_ = Phase::kSearching;
  return nextViewpoint(robot, utime);
}

int Mission::minGainCells() const {
  return std::max(1,
                  static_cast<int>(config_.min_gain * static_cast<double>(views_->cells.size())));
}

bool Mission::follow(const Vec2& robot, std::int64_t utime, MissionGoal* goal) {
  Target& t = *target_;
  if (t.kind == GoalKind::kMarble) {
    auto it = marbles_.find(t.id);
    if (it == marbles_.end() || it->second.state != MarbleState::kPending) {
      target_.reset();  // collected, or gone from MARBLES
      return false;
    }
    if ((robot - it->second.position).norm() < config_.marble_phantom) {
      log(targetName() + " at " + at(it->second.position) +
          ": the robot stands on it and nothing was collected: not a marble, given up");
      giveUpTarget();
      return false;
    }
    if ((it->second.position - t.position).norm() > 0.5) {  // a better estimate: replan
      t.position = it->second.position;
      if (!plan(robot, utime, targetName())) {
        giveUpTarget();
        return false;
      }
    }
  } else {
    if (unseenGain(views_->candidates[static_cast<std::size_t>(t.id)], seen_) < minGainCells()) {
      ++views_done_;  // seen on the way: no need to go there
      target_.reset();
      return false;
    }
    if ((robot - t.position).norm() <= config_.viewpoint_tolerance) {
      ++views_done_;
      target_.reset();
      return false;
    }
  }
  PathFollower::Step s = t.follower->step(robot);
  if (s.remaining < t.best_remaining - config_.progress_step) {
    t.best_remaining = s.remaining;
    t.progress_utime = utime;
  }
  const bool blocked = utime - t.progress_utime > micros(config_.blocked_time);
  if (blocked || t.follower->offPath()) {
    const std::string why = blocked ? "no progress for " + fmt(config_.blocked_time) + " s"
                                    : "off the path by " + fmt(s.off_path, 2) + " m";
    if (++t.replans > config_.max_replans) {
      auto it = marbles_.find(t.id);
      if (t.kind == GoalKind::kMarble && it != marbles_.end() &&
          ++it->second.attempts < config_.marble_attempts) {
        // Stuck on the way is not proof it cannot be reached: try again later, from
        // wherever the search has taken the robot by then.
        it->second.retry_utime = utime + micros(config_.marble_retry);
        log(targetName() + ": " + why + " after " + std::to_string(config_.max_replans) +
            " replans: left for " + fmt(config_.marble_retry, 0) + " s");
        target_.reset();
        return false;
      }
      log(targetName() + ": " + why + " after " + std::to_string(config_.max_replans) +
          " replans: given up");
      giveUpTarget();
      return false;
    }
    log(targetName() + ": " + why + ": replanning");
    if (!plan(robot, utime, targetName())) {
      giveUpTarget();
      return false;
    }
    s = t.follower->step(robot);
  }
  // The last stretch to a marble in plain view (the path left is nearly straight) is a
  // KIND_MARBLE goal: control then drives into it instead of stopping short.
  const double straight = (t.position - robot).norm();
  const auto marble = marbles_.find(t.id);
  const bool confirmed = marble != marbles_.end() && marble->second.confirmed;
  if (t.kind == GoalKind::kMarble && confirmed && s.remaining <= config_.marble_approach &&
      s.remaining <= 1.05 * straight + 0.2) {
    *goal = {GoalKind::kMarble, t.position, t.id, 0.0};
  } else {
    const int id = t.kind == GoalKind::kMarble ? t.id : status_.current_room;
    const double tolerance = s.final ? 0.5 * config_.viewpoint_tolerance : s.tolerance;
    *goal = {GoalKind::kWaypoint, s.waypoint, id, tolerance};
  }
  return true;
}

void Mission::updateState() {
  switch (phase_) {
    case Phase::kWaiting:
      status_.state = "waiting";
      break;
    case Phase::kSearching:
      status_.state = "searching";
      break;
    case Phase::kCollecting:
      status_.state = "collecting";
      break;
    case Phase::kDone:
      status_.state = "done";
      break;
    case Phase::kFailed:
      status_.state = "failed";
      break;
  }
  if (unreachable_this_tick_ && !ended()) status_.state = "unreachable";
}

void Mission::end(Phase phase, const std::string& reason) {
  phase_ = phase;
  status_.end_reason = reason;
  target_.reset();
  updateState();
  log(std::string("mission ") + (phase == Phase::kDone ? "done" : "failed") + " (" + reason +
      "): " + std::to_string(status_.marbles_collected) + " marbles collected, " +
      std::to_string(status_.rooms_searched.size()) + " rooms searched, " +
      std::to_string(status_.rooms_given_up.size()) + " given up, " + fmt(status_.distance) +
      " m driven");
}

void Mission::lookAhead(std::int64_t utime, const Pose2D& pose) {
  look_ahead_ = Look{utime, pose, seen_.unseenInView(pose, config_.sensors)};
}

std::vector<std::string> Mission::takeLog() {
  std::vector<std::string> out = std::move(pending_log_);
  pending_log_.clear();
  return out;
}

MissionStep Mission::step(std::int64_t utime, const Pose2D& pose) {
  const Vec2 robot(pose.x, pose.y);
  if (!start_utime_) start_utime_ = utime;
  now_utime_ = utime;
  if (last_position_) status_.distance += (robot - *last_position_).norm();
  last_position_ = robot;
  const bool looked = look_ahead_ && look_ahead_->utime == utime && look_ahead_->pose.x == pose.x &&
                      look_ahead_->pose.y == pose.y && look_ahead_->pose.theta == pose.theta;
  if (looked) {
    seen_.markAll(look_ahead_->cells);
  } else {
    seen_.look(pose, config_.sensors);
  }
  look_ahead_.reset();
  new_path_.reset();

  MissionStep out;
  const double elapsed = (utime - *start_utime_) * kMicro;
  if (!ended()) {
    updateMarbles(utime);
    if (remaining_ == 0) {
      end(Phase::kDone, "all_collected");
    } else if (elapsed > config_.time_budget) {
      end(Phase::kFailed, "time_budget");
    }
  }
  if (phase_ == Phase::kWaiting && (room_plan_ || elapsed >= config_.plan_wait)) {
    buildRoomQueue(robot);
    phase_ = Phase::kSearching;
  }
  if (phase_ == Phase::kSearching || phase_ == Phase::kCollecting) {
    // A few target changes per tick at most, so that every tick ends.
    for (int attempt = 0; attempt < 8; ++attempt) {
      if (target_ && target_->kind == GoalKind::kWaypoint && nearestPendingMarble(robot)) {
        target_.reset();  // a marble in sight comes first
      }
      if (!target_ && !chooseTarget(robot, utime)) {
        end(Phase::kDone, "all_rooms_searched");
        break;
      }
      if (follow(robot, utime, &out.goal)) break;
    }
  }

  updateState();
  unreachable_this_tick_ = false;  // (set since the last step, sightings included)
  out.status = status_;
  out.path = std::move(new_path_);
  out.log = std::move(pending_log_);
  pending_log_.clear();
  out.ended = ended();
  return out;
}

}  // namespace marblebot::planning
