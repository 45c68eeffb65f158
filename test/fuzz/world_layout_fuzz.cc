// libFuzzer: a world layout file (worlds/src/<name>.layout.yaml, docs/worlds.md), parsed
// and, when it is accepted, drawn.
#include "common/world_layout.h"
#include "test/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = marblebot::fuzz::writeScratch("fuzz.layout.yaml", data, size);
  marblebot::fuzz::onlyInputErrors("layout", [&] {
    const marblebot::WorldLayout layout = marblebot::parseWorldLayout(path);
    // A layout's size is checked before drawing; a huge one is refused, not drawn.
    (void)marblebot::drawWorldLayout(layout);
  });
  return 0;
}
