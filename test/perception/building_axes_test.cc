// The building's axes from a sweep's wall lines: found when long lines agree on them modulo a
// quarter turn, refused when they are few, short or disagree.
#include "perception/building_axes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace marblebot::perception {
namespace {

// A line of normal angle `alpha` and the given length (its position does not vote).
Line lineOf(double alpha, double length) {
  Line line;
  line.alpha = alpha;
  const Vec2 along(-std::sin(alpha), std::cos(alpha));
  line.p0 = Vec2::Zero();
  line.p1 = length * along;
  return line;
}

// The angle between the axis found and `expected`, modulo a quarter turn.
double offAxes(const Vec2& axis, double expected) {
  const double d = std::remainder(std::atan2(axis.y(), axis.x()) - expected, M_PI / 2);
  return std::abs(d);
}

TEST(BuildingAxes, WallsAlongBothAxesInEitherOrientationAgree) {
  const double a = 0.3;
  const std::vector<Line> lines{lineOf(a, 2.0), lineOf(a + M_PI / 2, 1.5), lineOf(a - M_PI, 1.2),
                                lineOf(a - M_PI / 2, 3.0)};
  const auto axis = buildingAxis(lines, BuildingAxesConfig{});
  ASSERT_TRUE(axis);
  EXPECT_NEAR(axis->norm(), 1.0, 1e-12);
  EXPECT_LT(offAxes(*axis, a), 1e-9);
}

// Lines off the axes by a little pull the axis by their share of the length.
TEST(BuildingAxes, TheAxisIsTheLengthWeightedMeanDirection) {
  const std::vector<Line> lines{lineOf(0.0, 3.0), lineOf(M_PI / 2 + 0.04, 1.0)};
  const auto axis = buildingAxis(lines, BuildingAxesConfig{});
  ASSERT_TRUE(axis);
  EXPECT_NEAR(std::atan2(axis->y(), axis->x()), 0.01, 2e-4);  // 0.04 × 1/4, to first order
}

TEST(BuildingAxes, TooLittleWallOrDisagreeingWallsGiveNoAxes) {
  const BuildingAxesConfig config;
  // Long lines 45° apart cancel.
  EXPECT_FALSE(buildingAxis(std::vector<Line>{lineOf(0.0, 2.0), lineOf(M_PI / 4, 2.0)}, config));
  // Agreeing, but 2.9 m in all (3 m needed).
  EXPECT_FALSE(buildingAxis(std::vector<Line>{lineOf(0.0, 1.5), lineOf(0.0, 1.4)}, config));
  // Short lines do not vote: 4 m of 0.9 m lines.
  std::vector<Line> short_lines(4, lineOf(0.0, 0.9 * config.min_length));
  EXPECT_FALSE(buildingAxis(short_lines, config));
  short_lines.push_back(lineOf(0.0, 3.0));
  EXPECT_TRUE(buildingAxis(short_lines, config));
  EXPECT_FALSE(buildingAxis(std::vector<Line>{}, config));
}

// The coherence bound: one wall a tenth of the length 0.2 rad off the others passes at 0.9,
// one as long 0.5 rad off does not.
TEST(BuildingAxes, CoherenceIsTheVotesAgreement) {
  const BuildingAxesConfig config;
  EXPECT_TRUE(buildingAxis(std::vector<Line>{lineOf(0.0, 9.0), lineOf(0.2, 1.0)}, config));
  EXPECT_FALSE(buildingAxis(std::vector<Line>{lineOf(0.0, 3.0), lineOf(0.5, 3.0)}, config));
}

}  // namespace
}  // namespace marblebot::perception
