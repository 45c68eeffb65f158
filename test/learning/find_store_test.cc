// The store of finds: round trip, atomic write, corrupt and unreadable files refused with
// the file and field named and left untouched (a copy kept), and the probabilities.
#include "learning/find_store.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/input_error.h"
#include "learning/run_tracker.h"

namespace ml = marblebot::learning;
namespace fs = std::filesystem;

namespace {

std::string freshDir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/find_store_" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

ml::RunRecord someRun() {
  ml::RunRecord run;
  run.finds = {{3, 2}, {5, 1}};
  run.times = {10.5, 20.0, 33.25};
  run.collected = 3;
  run.total = 5;
  run.sim_time = 120.0;
  run.policy = "q_learning";
  run.order = {3, 5, 4, 2, 1};
  return run;
}

std::string errorLoading(const std::string& path) {
  try {
    ml::FindStore::load(path);
  } catch (const marblebot::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(FindStore, RoundTripAndMissingFileIsEmpty) {
  const std::string dir = freshDir("round_trip");
  const std::string path = dir + "/sub/finds.json";
  EXPECT_TRUE(ml::FindStore::load(path).runs("fiveroom").empty());
  ml::FindStore store;
  store.addRun("fiveroom", someRun());
  store.addRun("fiveroom", someRun());
  store.addRun("bigworld", someRun());
  store.save(path);  // creates sub/
  const ml::FindStore back = ml::FindStore::load(path);
  ASSERT_EQ(back.runs("fiveroom").size(), 2u);
  EXPECT_EQ(back.runs("bigworld").size(), 1u);
  EXPECT_EQ(back.runs("fiveroom")[1].times, someRun().times);
  EXPECT_EQ(back.runs("fiveroom")[0].order, someRun().order);
  EXPECT_EQ(back.totals("fiveroom"), (std::map<int, int>{{3, 4}, {5, 2}}));
}

// The write goes to a temporary file that is renamed over the store: the store's inode
// changes, no temporary is left, and a store that cannot be replaced is left as it was.
TEST(FindStore, WriteIsAtomic) {
  const std::string dir = freshDir("atomic");
  const std::string path = dir + "/finds.json";
  ml::FindStore store;
  store.addRun("w", someRun());
  store.save(path);
  struct stat before {};
  ASSERT_EQ(::stat(path.c_str(), &before), 0);
  store.addRun("w", someRun());
  store.save(path);
  struct stat after {};
  ASSERT_EQ(::stat(path.c_str(), &after), 0);
  EXPECT_NE(before.st_ino, after.st_ino) << "written in place, not renamed over";
  for (const auto& entry : fs::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().filename(), "finds.json") << "left behind: " << entry.path();
  }
  // The temporary cannot be made (a folder is in its place): the old store stays whole.
  const std::string old = slurp(path);
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  fs::create_directory(tmp);
  store.addRun("w", someRun());
  EXPECT_THROW(store.save(path), std::runtime_error);
  EXPECT_EQ(slurp(path), old);
  fs::remove(tmp);
}

TEST(FindStore, CorruptStoreIsRefusedNamingTheFieldAndKept) {
  const std::string dir = freshDir("corrupt");
  const std::string path = dir + "/finds.json";
  const std::string bad =
      R"({"version": 1, "worlds": {"w": {"runs": [{"finds": {"3": "two"}, "times": [], "collected": 0, "total": 5, "sim_time": 1}]}}})";
  std::ofstream(path) << bad;
  const std::string error = errorLoading(path);
  EXPECT_EQ(error.rfind(path + ": worlds.w.runs[0].finds.3: not a whole number", 0), 0u) << error;
  EXPECT_NE(error.find(path + ".corrupt-1"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos);
  EXPECT_EQ(slurp(path), bad) << "the store itself must not change";
  EXPECT_EQ(slurp(path + ".corrupt-1"), bad);
  // A second refusal keeps a second copy, never over the first.
  errorLoading(path);
  EXPECT_TRUE(fs::exists(path + ".corrupt-2"));
  // Truncated JSON (a crash of some other writer) and wrong shapes.
  std::ofstream(path, std::ios::trunc) << R"({"version": 1, "worlds": {"w": {"ru)";
  EXPECT_EQ(errorLoading(path).rfind(path + ": not JSON", 0), 0u);
  // A number beyond a double (found by fuzz.learner_store): the parser's out_of_range.
  std::ofstream(path, std::ios::trunc) << "333333311E3333333311";
  EXPECT_EQ(errorLoading(path).rfind(path + ": not JSON (a number out of range)", 0), 0u);
  std::ofstream(path, std::ios::trunc) << R"({"version": 2, "worlds": {}})";
  EXPECT_EQ(errorLoading(path).rfind(path + ": version: not 1", 0), 0u);
  std::ofstream(path, std::ios::trunc)
      << R"({"version": 1, "worlds": {"w": {"runs": [{"finds": {}}]}}})";
  EXPECT_EQ(errorLoading(path).rfind(path + ": worlds.w.runs[0].times: missing", 0), 0u);
  // A time or a run's length that is not a number.
  std::ofstream(path, std::ios::trunc)
      << R"({"version": 1, "worlds": {"w": {"runs": [{"finds": {}, "times": [1.5, "2"], "collected": 0, "total": 5, "sim_time": 1}]}}})";
  EXPECT_EQ(errorLoading(path).rfind(path + ": worlds.w.runs[0].times[1]: not a number", 0), 0u)
      << errorLoading(path);
  std::ofstream(path, std::ios::trunc)
      << R"({"version": 1, "worlds": {"w": {"runs": [{"finds": {}, "times": [], "collected": 0, "total": 5, "sim_time": true}]}}})";
  EXPECT_EQ(errorLoading(path).rfind(path + ": worlds.w.runs[0].sim_time: not a number", 0), 0u)
      << errorLoading(path);
}

TEST(FindStore, UnreadableStoreIsRefused) {
  const std::string dir = freshDir("unreadable");
  const std::string path = dir + "/finds.json";
  fs::create_directory(path);  // unreadable as a file, also for root
  EXPECT_EQ(errorLoading(path), path + ": not a file");
  if (::geteuid() != 0) {
    const std::string file = dir + "/locked.json";
    std::ofstream(file) << "{}";
    fs::permissions(file, fs::perms::none);
    EXPECT_EQ(errorLoading(file), file + ": cannot read the store");
    fs::permissions(file, fs::perms::owner_all);
  }
}

// A MARBLE_EVENT whose counts a store cannot hold is ignored, so the store the learner
// saves always loads again (found by fuzz_learner_messages: total = 2^31 - 1 was kept,
// and the next start refused the store).
TEST(RunTracker, CountsBeyondTheStoreAreIgnoredAndTheSavedStoreLoads) {
  ml::RunTracker tracker([](double, double) { return 1; });
  EXPECT_FALSE(tracker.offer({1000000, 0, 0.0, 0.0, 1, true, 0, 2147483647}));
  EXPECT_FALSE(tracker.offer({1000000, 1, 0.0, 0.0, 1, true, 2147483647, 2}));
  EXPECT_TRUE(tracker.offer({2000000, 2, 0.0, 0.0, 1, true, 1, 2}));
  EXPECT_EQ(tracker.record().total, 2);
  const fs::path dir = fs::temp_directory_path() / ("run_tracker_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  ml::FindStore store;
  store.addRun("w", tracker.record());
  store.save((dir / "finds.json").string());
  EXPECT_EQ(ml::FindStore::load((dir / "finds.json").string()).runs("w").size(), 1u);
  // The largest counts the store holds are kept, and that store loads too.
  ml::RunTracker largest([](double, double) { return 1; });
  EXPECT_FALSE(largest.offer({1000000, 0, 0.0, 0.0, 1, true, 0, ml::kStoreMaxCount + 1}));
  EXPECT_FALSE(largest.offer({1000000, 0, 0.0, 0.0, 1, true, ml::kStoreMaxCount + 1, 2}));
  EXPECT_TRUE(
      largest.offer({1000000, 0, 0.0, 0.0, 1, true, ml::kStoreMaxCount, ml::kStoreMaxCount}));
  EXPECT_EQ(largest.record().total, ml::kStoreMaxCount);
  ml::FindStore big;
  big.addRun("w", largest.record());
  big.save((dir / "big.json").string());
  EXPECT_EQ(ml::FindStore::load((dir / "big.json").string()).runs("w").at(0).total,
            ml::kStoreMaxCount);
  fs::remove_all(dir);
}

TEST(RoomProbabilities, UniformPriorThenAreaNormalisedFinds) {
  const std::map<int, double> areas = {{1, 100.0}, {2, 300.0}};
  // No finds: the density is uniform over the floor, so every room alike.
  auto p = ml::roomProbabilities({}, areas, 20.0);
  EXPECT_NEAR(p[1], 0.5, 1e-12);
  EXPECT_NEAR(p[2], 0.5, 1e-12);
  // No prior: the seed's table 3 rule, count / total / area, normalised.
  p = ml::roomProbabilities({{1, 10}, {2, 10}}, areas, 0.0);
  EXPECT_NEAR(p[1], 0.75, 1e-12);  // (0.5/100) / (0.5/100 + 0.5/300)
  EXPECT_NEAR(p[2], 0.25, 1e-12);
  // Prior 20 by area (α = 5, 15) with 20 finds in room 1: shares 25/40, 15/40.
  p = ml::roomProbabilities({{1, 20}}, areas, 20.0);
  const double d1 = 25.0 / 40.0 / 100.0, d2 = 15.0 / 40.0 / 300.0;
  EXPECT_NEAR(p[1], d1 / (d1 + d2), 1e-12);
  // The seed's table 3 from its table 2 needs the room areas, which it does not give;
  // finds in a room outside the graph are ignored.
  p = ml::roomProbabilities({{7, 50}}, areas, 20.0);
  EXPECT_NEAR(p[1], 0.5, 1e-12);
  // A room of no floor (a label with no free cell left) takes 0, whatever was found in
  // it, and the others share the whole; with no floor at all, every room alike.
  p = ml::roomProbabilities({{1, 5}, {3, 5}}, {{1, 100.0}, {2, 300.0}, {3, 0.0}}, 0.0);
  EXPECT_NEAR(p[1], 1.0, 1e-12);
  EXPECT_EQ(p[2], 0.0);
  EXPECT_EQ(p[3], 0.0);
  p = ml::roomProbabilities({{1, 5}}, {{1, 0.0}, {2, 0.0}}, 20.0);
  EXPECT_NEAR(p[1], 0.5, 1e-12);
  EXPECT_NEAR(p[2], 0.5, 1e-12);
}

TEST(RunTracker, CountsEachMarbleOnceInItsRoom) {
  ml::RunTracker tracker([](double x, double) { return x > 0 ? 2 : 0; });
  EXPECT_TRUE(tracker.offer({1000000, 0, 1.0, 0.0, 3, true, 4, 5}));
  EXPECT_FALSE(tracker.offer({1100000, 0, 1.0, 0.0, 3, true, 4, 5}));   // the same marble
  EXPECT_FALSE(tracker.offer({1200000, 1, 1.0, 0.0, 3, false, 4, 5}));  // not a collection
  EXPECT_TRUE(tracker.offer({2000000, 2, 1.0, 0.0, 0, true, 3, 5}));    // no room: by position
  EXPECT_TRUE(tracker.offer({3000000, 3, -1.0, 0.0, 0, true, 2, 5}));   // in no room at all
  const ml::RunRecord& run = tracker.record();
  EXPECT_EQ(run.finds, (std::map<int, int>{{2, 1}, {3, 1}}));
  EXPECT_EQ(run.collected, 3);
  EXPECT_EQ(run.total, 5);
  EXPECT_EQ(tracker.unplaced(), 1);
  EXPECT_EQ(run.times, (std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_DOUBLE_EQ(ml::timeToFraction(run, 0.6), 3.0);  // the 3rd of 5
  EXPECT_LT(ml::timeToFraction(run, 0.9), 0.0);         // the 5th never came
}
