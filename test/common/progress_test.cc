#include "common/progress.h"

#include <gtest/gtest.h>

#include <sstream>

namespace marblebot {
namespace {

// A clock the test moves by hand, and the lines written.
struct Harness {
  double now = 100.0;
  std::ostringstream out;
  Progress make(long total, Progress::Options options = {}) {
    return Progress(
        "eval", total, out, [this] { return now; }, options);
  }
};

TEST(Progress, LinesAtEachTenthWithTimeLeft) {
  Harness h;
  Progress p = h.make(20);
  for (int i = 0; i < 4; ++i) {
    h.now += 3.0;
    p.step();
  }
  // 1/20 is not yet a tenth; 2/20 is, and so is 4/20: two lines, each with the time left
  // from the mean time a trial took so far.
  EXPECT_EQ(h.out.str(),
            "eval: 2/20 trials, 10 %, 0:06 elapsed, 0:54 left\n"
            "eval: 4/20 trials, 20 %, 0:12 elapsed, 0:48 left\n");
}

TEST(Progress, LastLineSaysDoneOnceAndFinishAddsNothing) {
  Harness h;
  Progress::Options o;
  o.unit = "runs";
  Progress p = h.make(3, o);
  h.now += 10;
  p.step(3, "all three");
  p.finish();
  p.finish();
  EXPECT_EQ(h.out.str(), "eval: 3/3 runs, 100 %, 0:10 elapsed, done; all three\n");
}

// Nothing to do (a total of 0): done at once, with no share of the total to give.
TEST(Progress, ATotalOfNoneIsDoneWithoutAShare) {
  Harness h;
  Progress p = h.make(0);
  EXPECT_EQ(p.status(), "0/0 trials, 0:00 elapsed, done");
}

TEST(Progress, NotesWithoutAProgressLineStillGetALine) {
  Harness h;
  Progress p = h.make(20);
  h.now += 1;
  p.step(1, "room 3 reached");
  h.now += 1;
  p.step(1, "room 4 reached");
  EXPECT_EQ(h.out.str(),
            "eval: room 3 reached\n"
            "eval: 2/20 trials, 10 %, 0:02 elapsed, 0:18 left; room 4 reached\n");
}

TEST(Progress, LineAtLeastEveryIntervalBetweenTenths) {
  Harness h;
  Progress::Options o;
  o.line_interval_s = 30.0;
  Progress p = h.make(1000, o);
  h.now += 29;
  p.step();  // 29 s: neither a tenth nor the interval
  h.now += 2;
  p.step();  // 31 s since the start: 15.5 s a trial x 998 left
  EXPECT_EQ(h.out.str(), "eval: 2/1000 trials, 0 %, 0:31 elapsed, 4:17:49 left\n");
  h.out.str("");
  h.now += 29;
  p.step();  // 29 s after that line: none
  EXPECT_EQ(h.out.str(), "");
  h.now += 1;
  p.step();  // 30 s after it: the next, 15.25 s a trial x 996 left
  EXPECT_EQ(h.out.str(), "eval: 4/1000 trials, 0 %, 1:01 elapsed, 4:13:09 left\n");
}

TEST(Progress, EveryStepWithNotesAndAnUnfinishedEnd) {
  Harness h;
  Progress::Options o;
  o.started_at = 40.0;
  o.every_step = true;
  Progress p = h.make(4, o);
  p.step(1, "seed 101: 20/20 marbles");
  p.finish();  // stopped early: the count as it is
  EXPECT_EQ(h.out.str(),
            "eval: 1/4 trials, 25 %, 1:00 elapsed, 3:00 left; seed 101: 20/20 marbles\n"
            "eval: 1/4 trials, 25 %, 1:00 elapsed, 3:00 left\n");
}

TEST(Progress, NothingDoneYetHasNoTimeLeft) {
  Harness h;
  const Progress p = h.make(5);
  h.now += 3725;
  EXPECT_EQ(p.status(), "0/5 trials, 0 %, 1:02:05 elapsed, time left unknown");
}

TEST(Progress, TerminalRedrawsOneLineAndKeepsLogLinesAboveIt) {
  Harness h;
  {
    Progress::Options o;
    o.terminal = true;
    o.bar_width = 4;
    Progress p = h.make(2, o);
    h.now += 1;
    p.step();
    p.log("a warning");
    h.now += 1;
    p.step();
  }
  // 1 s for 1 of 2: 0:01 left.
  const std::string bar1 = "eval [##..] 1/2 trials, 50 %, 0:01 elapsed, 0:01 left";
  const std::string bar2 = "eval [####] 2/2 trials, 100 %, 0:02 elapsed, done";
  EXPECT_EQ(h.out.str(),
            "\r\x1b[K" + bar1 + "\r\x1b[Ka warning\n\r\x1b[K" + bar1 + "\r\x1b[K" + bar2 + "\n");
}

// A terminal bar is redrawn at most every redraw_interval_s (0.2 s by default): steps in
// between only count, until the interval has passed or the work is done.
TEST(Progress, TerminalRedrawsAtMostEveryInterval) {
  Harness h;
  {
    Progress::Options o;
    o.terminal = true;
    o.bar_width = 4;
    Progress p = h.make(4, o);
    h.now += 1;
    p.step();  // the first bar: drawn at once
    h.now += 0.1;
    p.step();  // 0.1 s later: not redrawn
    h.now += 0.15;
    p.step();  // 0.25 s after the last bar: redrawn
    h.now += 0.05;
    p.step();  // done: drawn whatever the interval
  }
  const std::string bar1 = "eval [#...] 1/4 trials, 25 %, 0:01 elapsed, 0:03 left";
  const std::string bar3 = "eval [###.] 3/4 trials, 75 %, 0:01 elapsed, 0:00 left";
  const std::string bar4 = "eval [####] 4/4 trials, 100 %, 0:01 elapsed, done";
  EXPECT_EQ(h.out.str(), "\r\x1b[K" + bar1 + "\r\x1b[K" + bar3 + "\r\x1b[K" + bar4 + "\n");
}

TEST(Progress, Durations) {
  EXPECT_EQ(Progress::formatDuration(0), "0:00");
  EXPECT_EQ(Progress::formatDuration(59.6), "1:00");
  EXPECT_EQ(Progress::formatDuration(3599), "59:59");
  EXPECT_EQ(Progress::formatDuration(3600), "1:00:00");
  EXPECT_EQ(Progress::formatDuration(-4), "0:00");
}

}  // namespace
}  // namespace marblebot
