// TickLedger: gaps in the ticks counted as lost, late answers, skips by reason; the
// percentiles of DurationSamples.
#include "common/tick_ledger.h"

#include <gtest/gtest.h>

#include "common/latest_input.h"
#include "common/tick_timing.h"

namespace marblebot {
namespace {

TEST(TickLedger, EveryTickAnsweredInOrderIsNeitherLateNorSkipped) {
  TickLedger ledger;
  for (int k = 0; k < 10; ++k) {
    ledger.received("SCAN", k);
    ledger.answered("SCAN", k);
  }
  EXPECT_EQ(ledger.answered(), 10);
  EXPECT_EQ(ledger.skipped(), 0);
  EXPECT_EQ(ledger.late(), 0);
  EXPECT_EQ(ledger.summary(), "SCAN: 10 answered, 0 late, skipped none");
}

TEST(TickLedger, AGapInTheTicksIsCountedAsLost) {
  TickLedger ledger;
  for (int k : {0, 1, 2, 5, 6, 9}) ledger.received("SCAN", k);
  EXPECT_EQ(ledger.streams().at("SCAN").skipped.at("lost"), 4);  // 3, 4, 7, 8
  EXPECT_EQ(ledger.skipped(), 4);
}

// Tick 0 is a tick like any other: the stride learnt from 0 to 1 makes 3 a gap of one.
TEST(TickLedger, TheStrideFromTickZeroCounts) {
  TickLedger ledger;
  for (int k : {0, 1, 3}) ledger.received("SCAN", k);
  EXPECT_EQ(ledger.skipped(), 1);  // 2
}

TEST(TickLedger, GapsAreNotCountedWhereTheNodeCountsThemItself) {
  TickLedger ledger;
  for (int k : {0, 1, 5}) ledger.received("DRIVE", k, false);
  EXPECT_EQ(ledger.skipped(), 0);
}

TEST(TickLedger, TheStrideOfASlowerStreamIsNotAGap) {
  TickLedger ledger;
  for (int k : {0, 2, 4, 6, 10}) ledger.received("CAMERA", k);
  EXPECT_EQ(ledger.skipped(), 1);  // 8
}

TEST(TickLedger, ARestartStartsTheSequenceOverAndARepeatIsNoGap) {
  TickLedger ledger;
  for (int k : {0, 1, 2, 2, 0, 1, 2}) ledger.received("SCAN", k);
  EXPECT_EQ(ledger.skipped(), 0);
  EXPECT_EQ(ledger.streams().at("SCAN").received, 7);
}

// A repeat keeps the stride it has learnt: a gap right after it is still a gap.
TEST(TickLedger, AGapRightAfterARepeatIsCountedAsLost) {
  TickLedger ledger;
  for (int k : {0, 1, 2, 2, 5}) ledger.received("SCAN", k);
  EXPECT_EQ(ledger.skipped(), 2);  // 3, 4
}

TEST(TickLedger, AnAnswerToAnOlderTickThanTheNewestInputIsLate) {
  TickLedger ledger;
  ledger.received("SCAN", 0);
  ledger.received("SCAN", 1);
  ledger.answered("SCAN", 0);
  ledger.answered("SCAN", 1);
  EXPECT_EQ(ledger.late(), 1);
  EXPECT_EQ(ledger.answered(), 2);
}

TEST(TickLedger, SkipsAreCountedByReasonAndSummedOverStreams) {
  TickLedger ledger;
  ledger.skipped("SCAN", "superseded", 3);
  ledger.skipped("SCAN", "no_pose");
  ledger.skipped("CAMERA", "superseded");
  EXPECT_EQ(ledger.skipped(), 5);
  EXPECT_EQ(ledger.summary(),
            "CAMERA: 0 answered, 0 late, skipped superseded=1; "
            "SCAN: 0 answered, 0 late, skipped no_pose=1 superseded=3");
}

TEST(DurationSamples, NearestRankQuantiles) {
  DurationSamples samples;
  EXPECT_EQ(samples.quantile(0.5), 0.0);
  for (int i = 1; i <= 100; ++i) samples.add(i);
  EXPECT_DOUBLE_EQ(samples.quantile(0.5), 50.0);
  EXPECT_DOUBLE_EQ(samples.quantile(0.99), 99.0);
  EXPECT_DOUBLE_EQ(samples.quantile(1.0), 100.0);
  EXPECT_DOUBLE_EQ(samples.mean(), 50.5);
  // The same values in a scrambled order (i · 37 mod 101 runs over 1..100).
  DurationSamples scrambled;
  for (int i = 1; i <= 100; ++i) scrambled.add(i * 37 % 101);
  for (const double q : {0.01, 0.25, 0.5, 0.9, 0.99, 1.0}) {
    EXPECT_DOUBLE_EQ(scrambled.quantile(q), samples.quantile(q)) << q;
  }
}

TEST(TickTiming, EndTickClosesTheComputeSinceThePreviousOne) {
  TickTiming timing;
  timing.addCompute(1.0);
  timing.addCompute(2.0);
  timing.endTick();
  timing.endTick();
  EXPECT_EQ(timing.tick_compute.count(), 2);
  EXPECT_DOUBLE_EQ(timing.tick_compute.quantile(1.0), 3.0);
  EXPECT_DOUBLE_EQ(timing.tick_compute.quantile(0.0), 0.0);
  EXPECT_DOUBLE_EQ(timing.compute_ms, 3.0);
}

TEST(LatestInput, KeepsTheNewestAndSaysWhenItReplacedOne) {
  LatestInput<int> latest;
  EXPECT_FALSE(latest.offer(1));
  EXPECT_TRUE(latest.offer(2));
  EXPECT_TRUE(latest.offer(3));
  EXPECT_EQ(latest.take(), 3);
  EXPECT_FALSE(latest.take().has_value());
  EXPECT_FALSE(latest.offer(4));  // nothing was waiting
}

}  // namespace
}  // namespace marblebot
