// common/rng.h: the project's own draws give pinned numbers for a seed, whatever the
// standard library (its distributions are not specified bit for bit; mt19937_64 is).
#include "common/rng.h"

#include <gtest/gtest.h>

#include <cmath>

namespace marblebot {
namespace {

TEST(Rng, TheEngineIsTheStandardOne) {
  std::mt19937_64 rng;  // default seed 5489: the standard fixes the 10000th output
  rng.discard(9999);
  EXPECT_EQ(rng(), 9981545732273789042ull);
}

TEST(Rng, DrawsOfSeed42ArePinned) {
  std::mt19937_64 rng(42);
  EXPECT_DOUBLE_EQ(uniform01(rng), 0.75515553295453897);
  EXPECT_DOUBLE_EQ(uniform(rng, -2.0, 3.0), 1.1951569692734871);
  EXPECT_EQ(uniformIndex(rng, 1000), 450u);
  EXPECT_DOUBLE_EQ(standardNormal(rng), 0.44435599535113213);
  EXPECT_DOUBLE_EQ(standardNormal(rng), -0.39659829333789298);
}

TEST(Rng, StandardNormalHasUnitMomentsAndStreamsDiffer) {
  std::mt19937_64 rng(7);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double z = standardNormal(rng);
    ASSERT_TRUE(std::isfinite(z));
    sum += z, sum2 += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
  EXPECT_NE(streamSeed(1, 0), streamSeed(1, 1));
  EXPECT_NE(streamSeed(1, 0), streamSeed(2, 0));
}

TEST(Rng, UniformIndexStaysInRange) {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 10000; ++i) ASSERT_LT(uniformIndex(rng, 7), 7u);
}

}  // namespace
}  // namespace marblebot
