#include "tools/viewer/video.h"

#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "common/log.h"

namespace marblebot::viewer {

VideoOut::VideoOut(std::string path, cv::Size size, double fps,
                   const std::vector<std::string>& codecs)
    : path_(std::move(path)) {
  for (const std::string& c : codecs) {
    if (c.size() != 4 || c == "none") continue;
    if (writer_.open(path_, cv::VideoWriter::fourcc(c[0], c[1], c[2], c[3]), fps, size)) {
      codec_ = c;
      return;
    }
  }
  sequence_dir_ = path_ + ".frames";
  std::filesystem::create_directories(sequence_dir_);
  logWarn("OpenCV cannot write ", path_, " with any of the codecs tried: writing PNG frames to ",
          sequence_dir_, "/ instead (ffmpeg -framerate ", fps, " -i ", sequence_dir_,
          "/frame_%06d.png ", path_, " makes the video)");
}

void VideoOut::write(const cv::Mat& frame) {
  if (writer_.isOpened()) {
    writer_.write(frame);
  } else {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%06d.png", frames_);
    if (!cv::imwrite(sequence_dir_ + name, frame)) {
      throw std::runtime_error("cannot write " + sequence_dir_ + name);
    }
  }
  ++frames_;
}

void VideoOut::close() {
  if (writer_.isOpened()) writer_.release();
}

std::string VideoOut::describe() const {
  return sequence_dir_.empty() ? path_ + " (" + codec_ + ")" : sequence_dir_ + "/ (PNG sequence)";
}

}  // namespace marblebot::viewer
