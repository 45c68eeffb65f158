// Projection onto a path and the carrot on drawn paths: what must hold for every path and
// robot position, checked against geometry computed here another way. Each path runs
// eastwards (x never falls), so every point on it has one arc length; some legs have length
// zero (a repeated vertex, as smoothing can leave).
#include <gtest/gtest.h>

#include <random>

#include "common/rng.h"
#include "planning/path_planner.h"

namespace marblebot::planning {
namespace {

constexpr int kPaths = 200;

std::vector<Vec2> drawPath(std::mt19937_64& rng) {
  const int n = 2 + static_cast<int>(uniformIndex(rng, 6));
  std::vector<Vec2> path{{uniform(rng, -5, 5), uniform(rng, -5, 5)}};
  for (int i = 1; i < n; ++i) {
    if (uniform01(rng) < 0.1) {  // a leg of length zero
      path.push_back(path.back());
      continue;
    }
    path.push_back(path.back() + Vec2(uniform(rng, 0.3, 4.0), uniform(rng, -3.0, 3.0)));
  }
  return path;
}

double length(const std::vector<Vec2>& path) {
  double total = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) total += (path[i] - path[i - 1]).norm();
  return total;
}

// The point of the path nearest to p, sampled every millimetre of every leg (the vertices
// included), and its arc length: an independent estimate of the projection.
struct Sampled {
  double distance = 1e18;
  double along = 0.0;
};
Sampled nearestSample(const std::vector<Vec2>& path, const Vec2& p) {
  Sampled best;
  double along = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double len = (path[i + 1] - path[i]).norm();
    const int n = std::max(1, static_cast<int>(len / 0.001));
    for (int k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      const double d = (p - (path[i] + t * (path[i + 1] - path[i]))).norm();
      if (d < best.distance - 1e-12) best = {d, along + t * len};
    }
    along += len;
  }
  if (path.size() == 1) best = {(p - path.front()).norm(), 0.0};
  return best;
}

// The arc length of a point on an eastward path (the first leg whose x range holds it).
double arcLengthOf(const std::vector<Vec2>& path, const Vec2& q) {
  double along = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec2 d = path[i + 1] - path[i];
    if (d.norm() > 0.0 && q.x() >= path[i].x() - 1e-9 && q.x() <= path[i + 1].x() + 1e-9) {
      return along + (q - path[i]).norm();
    }
    along += d.norm();
  }
  return along;
}

// Distance from q to the nearest leg of the path (exact, per leg).
double distanceToPath(const std::vector<Vec2>& path, const Vec2& q) {
  double best = (q - path.front()).norm();
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec2 d = path[i + 1] - path[i];
    const double t =
        d.squaredNorm() > 0 ? std::clamp((q - path[i]).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (q - (path[i] + t * d)).norm());
  }
  return best;
}

TEST(PathProjectionProperties, TheNearestPointItsDistanceAndItsArcLength) {
  std::mt19937_64 rng(20261224);
  for (int k = 0; k < kPaths; ++k) {
    const std::vector<Vec2> path = drawPath(rng);
    const double total = length(path);
    for (int j = 0; j < 5; ++j) {
      const Vec2 p(uniform(rng, path.front().x() - 3, path.back().x() + 3), uniform(rng, -9, 9));
      const PathProjection at = projectOntoPath(path, p);
      const Sampled sampled = nearestSample(path, p);
      SCOPED_TRACE(::testing::Message() << "path " << k << ", point " << p.transpose());
      ASSERT_NEAR(at.distance, sampled.distance, 1e-3);
      ASSERT_NEAR((p - at.closest).norm(), at.distance, 1e-9);
      ASSERT_NEAR(distanceToPath(path, at.closest), 0.0, 1e-9)
          << "the closest point is on the path";
      ASSERT_NEAR(at.progress, arcLengthOf(path, at.closest), 1e-6);
      ASSERT_NEAR(at.progress + at.remaining, total, 1e-9);
      ASSERT_LT(at.segment + 1, std::max<std::size_t>(path.size(), 2));
      ASSERT_NEAR(distanceToPath({path[at.segment], path[at.segment + 1]}, at.closest), 0.0, 1e-9)
          << "on the segment it names";
    }
  }
}

TEST(PathProjectionProperties, TheLookaheadPointIsThatFarOnAlongThePathOrItsEnd) {
  std::mt19937_64 rng(20261225);
  for (int k = 0; k < kPaths; ++k) {
    const std::vector<Vec2> path = drawPath(rng);
    const double total = length(path);
    const Vec2 p(uniform(rng, path.front().x() - 1, path.back().x() + 1), uniform(rng, -6, 6));
    const double progress = projectOntoPath(path, p).progress;
    for (double ahead : {0.0, 0.7, 2.0, 5.0, 100.0}) {
      SCOPED_TRACE(::testing::Message() << "path " << k << ", ahead " << ahead);
      const Vec2 q = lookaheadPoint(path, p, ahead);
      ASSERT_NEAR(distanceToPath(path, q), 0.0, 1e-9);
      ASSERT_NEAR(arcLengthOf(path, q), std::min(progress + ahead, total), 1e-6);
    }
  }
}

// A robot walking along each path 0–0.5 m beside it: progress never falls, the carrot is
// the point a whole number of lookaheads on (or the goal, when that reaches the end), never
// within the pass tolerance of the robot unless final, with the tolerance of its kind.
TEST(PathFollowerProperties, TheCarrotAlongAWalk) {
  std::mt19937_64 rng(20261226);
  const PathFollower::Config config{2.0, 1.5, 0.3, 1.0};
  for (int k = 0; k < kPaths; ++k) {
    const std::vector<Vec2> path = drawPath(rng);
    const double total = length(path);
    PathFollower follower(path, config);
    double last_progress = 0.0;
    for (double s = 0.0; s <= total + 0.5; s += 0.37) {
      const Vec2 robot = lookaheadPoint(path, path.front(), s) + Vec2(0.0, uniform(rng, -0.5, 0.5));
      const PathFollower::Step step = follower.step(robot);
      SCOPED_TRACE(::testing::Message() << "path " << k << ", robot " << robot.transpose());
      ASSERT_GE(step.progress, last_progress);
      last_progress = step.progress;
      ASSERT_NEAR(step.remaining, total - step.progress, 1e-9);
      ASSERT_NEAR(step.off_path, distanceToPath(path, robot), 1e-9);
      ASSERT_EQ(follower.offPath(), step.off_path > config.off_path_limit);
      ASSERT_FALSE(step.sighted) << "no clearance map, no pull-back";
      if (step.final) {
        ASSERT_EQ(step.waypoint, path.back());
        ASSERT_DOUBLE_EQ(step.tolerance, config.goal_tolerance);
        continue;
      }
      ASSERT_DOUBLE_EQ(step.tolerance, config.pass_tolerance);
      ASSERT_GE((step.waypoint - robot).norm(), config.pass_tolerance);
      const double ahead = arcLengthOf(path, step.waypoint) - step.progress;
      const double lookaheads = ahead / config.lookahead;
      ASSERT_NEAR(lookaheads, std::round(lookaheads), 1e-6) << "ahead " << ahead;
      ASSERT_GE(std::round(lookaheads), 1.0);
      for (int m = 1; m < std::lround(lookaheads); ++m) {  // each carrot passed over was too near
        const Vec2 passed =
            lookaheadPoint(path, path.front(), step.progress + m * config.lookahead);
        ASSERT_LT((passed - robot).norm(), config.pass_tolerance) << "carrot " << m;
      }
      ASSERT_LT(arcLengthOf(path, step.waypoint), total);
    }
  }
}

}  // namespace
}  // namespace marblebot::planning
