// The chord screen (perception/chord_screen.h) on three points of known shapes, with the
// detector's band for the 0.49 m section: radii 0.5ρ..1.5ρ, 1 cm of slack.
#include "perception/chord_screen.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace marblebot::perception {
namespace {

constexpr double kRho = 0.49, kSlack = 0.01;
const Vec2 kSensor(0.0, 0.0);

// The ends and middle of an arc of `radius` round `centre`, from angle mid − half to
// mid + half.
struct Three {
  Vec2 a, p, b;
};
Three arc(const Vec2& centre, double radius, double mid, double half) {
  auto at = [&](double t) { return Vec2(centre + radius * Vec2(std::cos(t), std::sin(t))); };
  return {at(mid - half), at(mid), at(mid + half)};
}

bool fits(const Three& t) {
  return chordFits(t.a, t.p, t.b, kSensor, 0.5 * kRho, 1.5 * kRho, kSlack);
}

TEST(ChordScreen, AMarbleArcFacingTheSensorPasses) {
  EXPECT_TRUE(fits(arc({3.0, 0.0}, kRho, std::numbers::pi, 0.7)));
  EXPECT_TRUE(fits(arc({2.0, 2.0}, kRho, -0.75 * std::numbers::pi, 1.0)));
  // The band's own ends: an arc of radius 1.5ρ and one of 0.5ρ.
  EXPECT_TRUE(fits(arc({3.0, 0.0}, 1.5 * kRho, std::numbers::pi, 0.5)));
  EXPECT_TRUE(fits(arc({3.0, 0.0}, 0.5 * kRho, std::numbers::pi, 0.9)));
}

TEST(ChordScreen, AStraightWallIsDropped) {
  EXPECT_FALSE(fits({{3.0, -0.5}, {3.0, 0.0}, {3.0, 0.5}}));
}

TEST(ChordScreen, AnArcCurvingAwayFromTheSensorIsDropped) {
  // A room's corner or a concave wall seen from inside: the same arc, turned away.
  EXPECT_FALSE(fits(arc({2.5, 0.0}, kRho, 0.0, 0.7)));
}

TEST(ChordScreen, ABendTighterThanTheBandIsDropped) {
  EXPECT_FALSE(fits(arc({3.0, 0.0}, 0.08, std::numbers::pi, 1.2)));
}

TEST(ChordScreen, ACurveWiderThanTheBandIsDropped) {
  EXPECT_FALSE(fits(arc({5.0, 0.0}, 4.0, std::numbers::pi, 0.3)));
}

TEST(ChordScreen, AChordOfLengthZeroIsDropped) {
  EXPECT_FALSE(chordFits({3.0, 0.0}, {2.8, 0.0}, {3.0, 0.0}, kSensor, 0.245, 0.735, kSlack));
}

}  // namespace
}  // namespace marblebot::perception
