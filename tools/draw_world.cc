// marblebot-draw-world: draws a world's images from its layout description.
// worlds/src/<name>.layout.yaml -> <out-dir>/<name>.png (white free, black wall) and
// <out-dir>/<name>_rooms.png (grey level = room label, 0 = wall or obstacle).
#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "common/cli.h"
#include "common/world_layout.h"

namespace {

namespace fs = std::filesystem;

// "bigworld.layout.yaml" -> "bigworld".
std::string worldName(const fs::path& layout) {
  std::string stem = layout.stem().string();
  const std::string suffix = ".layout";
  if (stem.ends_with(suffix)) stem.resize(stem.size() - suffix.size());
  return stem;
}

void writePng(const fs::path& path, const cv::Mat& image) {
  if (!cv::imwrite(path.string(), image)) {
    throw std::runtime_error("cannot write image '" + path.string() + "'");
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Draw a world's map image and rooms label image from its layout description "
      "(rooms, doorways, obstacles; see docs/worlds.md)."};
  std::string layout_path, out_dir, name;
  app.add_option("layout", layout_path, "layout file, e.g. worlds/src/bigworld.layout.yaml")
      ->required();
  app.add_option("--out-dir", out_dir, "folder for the PNGs (default: the layout's folder)");
  app.add_option("--name", name, "world name (default: the layout file name before .layout)");
  return marblebot::runMain("marblebot-draw-world", app, argc, argv, [&] {
    const auto layout = marblebot::parseWorldLayout(layout_path);
    const auto drawn = marblebot::drawWorldLayout(layout);
    const fs::path dir = out_dir.empty() ? fs::path(layout_path).parent_path() : fs::path(out_dir);
    if (name.empty()) name = worldName(layout_path);
    const fs::path map_path = dir / (name + ".png");
    const fs::path rooms_path = dir / (name + "_rooms.png");
    writePng(map_path, drawn.map);
    writePng(rooms_path, drawn.rooms);
    std::cerr << "marblebot-draw-world: " << layout_path << ": " << layout.width << " x "
              << layout.height << " px, " << layout.rooms.size() << " rooms, "
              << layout.doorways.size() << " doorways, " << layout.obstacles.size()
              << " obstacles -> " << map_path.string() << ", " << rooms_path.string() << '\n';
    return marblebot::kExitOk;
  });
}
