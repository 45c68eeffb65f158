// libFuzzer: a world's images. An input that starts with the PNG signature is the file
// itself (OpenCV's decoder, then ours); any other input describes an image: its first
// bytes give width, height and channels, the rest its pixels (cycled), so the fuzzer
// explores our code (thresholds, rooms, marble fit) rather than libpng. The image is loaded
// as a bare floor plan and as a world whose map and rooms it is.
#include <cstring>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "common/world.h"
#include "test/fuzz/fuzz_support.h"

namespace {

std::vector<std::uint8_t> pngOf(const std::uint8_t* data, std::size_t size) {
  static const std::uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (size >= 8 && std::memcmp(data, kPng, 8) == 0) return {data, data + size};
  if (size < 4) return {};
  const int width = 1 + data[0] % 48, height = 1 + data[1] % 48;
  const int channels[] = {1, 3, 4, 2};
  const int c = channels[data[2] % 4];
  cv::Mat image(height, width, CV_8UC(c == 2 ? 1 : c));
  const std::size_t n = size - 3;
  for (std::size_t i = 0; i < image.total() * image.elemSize(); ++i) {
    image.data[i] = data[3 + i % n];
  }
  std::vector<std::uint8_t> png;
  cv::imencode(".png", image, png);
  return png;
}

const char* kWorld =
    "image: fuzz.png\nresolution: 0.5\norigin: [0.0, 0.0, 0.0]\noccupied_thresh: 0.65\n"
    "free_thresh: 0.196\nnegate: 0\nrooms: fuzz.png\nrobot: { start: [1.0, 1.0, 0.0] }\n"
    "marbles: { count: 1, radius: 0.2, spawn_weights: { 1: 1.0, 255: 0.5 } }\n";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace mf = marblebot::fuzz;
  static const std::string world_path = mf::writeScratch(
      "world.yaml", reinterpret_cast<const std::uint8_t*>(kWorld), std::strlen(kWorld));
  const std::vector<std::uint8_t> png = pngOf(data, size);
  const std::string image_path = mf::writeScratch("fuzz.png", png.data(), png.size());
  mf::onlyInputErrors("floor plan", [&] {
    (void)marblebot::loadFloorPlan(image_path, marblebot::kReferenceResolution);
  });
  mf::onlyInputErrors("world image", [&] {
    const marblebot::World world = marblebot::loadWorld(world_path);
    (void)world.roomSummary();
  });
  return 0;
}
