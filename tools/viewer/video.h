// The viewer's video: an MP4 through OpenCV's VideoWriter, trying the codecs in order
// (Debian 12's OpenCV 4.6 writes both H.264 'avc1' and MPEG-4 'mp4v' through FFmpeg),
// and when none opens, a numbered PNG sequence beside the requested file, said once.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

namespace marblebot::viewer {

class VideoOut {
 public:
  // codecs: FourCC names tried in order; "png" (or none opening) gives the PNG sequence
  // in <path>.frames/frame_NNNNNN.png.
  VideoOut(std::string path, cv::Size size, double fps, const std::vector<std::string>& codecs);
  void write(const cv::Mat& frame);
  void close();
  int frames() const { return frames_; }
  // "out.mp4 (avc1)" or "out.mp4.frames/ (PNG sequence)".
  std::string describe() const;
  bool isSequence() const { return !sequence_dir_.empty(); }

 private:
  std::string path_;
  std::string codec_;
  std::string sequence_dir_;
  cv::VideoWriter writer_;
  int frames_ = 0;
};

}  // namespace marblebot::viewer
