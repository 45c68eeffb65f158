// libFuzzer: the learner's store of finds (learning/find_store.h), loaded as the learner
// loads it at start, then used as it uses it: totals per room, the room probabilities,
// the time to 90 % of each run. A refused store is kept as <file>.corrupt-<n>: those
// copies are removed after each input.
#include <filesystem>

#include "learning/find_store.h"
#include "test/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace ln = marblebot::learning;
  const auto dir = marblebot::fuzz::scratchDir() / "store";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "finds.json").string();
  marblebot::fuzz::writeScratch("store/finds.json", data, size);
  marblebot::fuzz::onlyInputErrors("find store", [&] {
    const ln::FindStore store = ln::FindStore::load(path);
    for (const char* world : {"bigworld", "fiveroom", "smallworld"}) {
      const auto totals = store.totals(world);
      std::map<int, double> areas;
      for (const auto& [room, n] : totals) areas[room] = 1.0 + room % 7;
      (void)ln::roomProbabilities(totals, areas, 20.0);
      for (const ln::RunRecord& run : store.runs(world)) (void)ln::timeToFraction(run, 0.9);
    }
  });
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    std::filesystem::remove(entry.path());
  }
  return 0;
}
