// libFuzzer: the learner's room-graph file (learning/examples/*.json, docs/learning.md),
// read as marblebot-learner solve reads it, and written back.
#include "learning/graph_file.h"
#include "test/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = marblebot::fuzz::writeScratch("graph.json", data, size);
  marblebot::fuzz::onlyInputErrors("room graph", [&] {
    const auto spec = marblebot::learning::readRoomGraph(path);
    (void)marblebot::learning::roomGraphToJson(spec).dump();
  });
  return 0;
}
