// libFuzzer: a world YAML (DESIGN.md's map_server format and its extensions), loaded with
// loadWorld. The images it may name are there: map.png (a 12 x 10 room) and rooms.png (its
// two room labels); anything else it names is missing, which must be an InputError too.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/world.h"
#include "test/fuzz/fuzz_support.h"

namespace {

void writeImages() {
  cv::Mat map(10, 12, CV_8UC1, cv::Scalar(255));
  cv::rectangle(map, {0, 0}, {11, 9}, cv::Scalar(0));  // a wall all round
  cv::Mat rooms(10, 12, CV_8UC1, cv::Scalar(0));
  rooms(cv::Rect(1, 1, 5, 8)).setTo(1);
  rooms(cv::Rect(6, 1, 5, 8)).setTo(2);
  const auto dir = marblebot::fuzz::scratchDir();
  cv::imwrite((dir / "map.png").string(), map);
  cv::imwrite((dir / "rooms.png").string(), rooms);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool ready = (writeImages(), true);
  (void)ready;
  const std::string path = marblebot::fuzz::writeScratch("world.yaml", data, size);
  marblebot::fuzz::onlyInputErrors("world yaml", [&] {
    const marblebot::World world = marblebot::loadWorld(path);
    (void)world.roomSummary();
  });
  return 0;
}
