#include <map>
#include <stdexcept>

#include "planning/segmentation.h"

namespace marblebot::planning {
namespace {

cv::Mat asLabels(const cv::Mat& image) {
  if (image.type() == CV_32S) return image;
  if (image.type() != CV_8U) throw std::invalid_argument("label image must be CV_8U or CV_32S");
  cv::Mat out;
  image.convertTo(out, CV_32S);
  return out;
}

// For each label on one side, the label on the other side it overlaps most and that
// overlap's share of it.
std::vector<SegmentationScore::Entry> bestOverlaps(
    const std::map<int, std::map<int, long>>& overlap, const std::map<int, long>& size) {
  std::vector<SegmentationScore::Entry> entries;
  for (const auto& [label, cells] : size) {
    SegmentationScore::Entry e;
    e.label = label;
    long best = 0;
    if (const auto it = overlap.find(label); it != overlap.end()) {
      for (const auto& [other, n] : it->second) {
        if (n > best) best = n, e.best_match = other;
      }
    }
    e.value = static_cast<double>(best) / static_cast<double>(cells);
    entries.push_back(e);
  }
  return entries;
}

double mean(const std::vector<SegmentationScore::Entry>& entries) {
  if (entries.empty()) return 0.0;
  double sum = 0.0;
  for (const auto& e : entries) sum += e.value;
  return sum / static_cast<double>(entries.size());
}

}  // namespace

SegmentationScore scoreSegmentation(const cv::Mat& segments_image, const cv::Mat& truth_image) {
  if (segments_image.size() != truth_image.size()) {
    throw std::invalid_argument("segmentation and truth differ in size");
  }
  const cv::Mat segments = asLabels(segments_image), truth = asLabels(truth_image);
  std::map<int, long> segment_size, truth_size;
  std::map<int, std::map<int, long>> by_truth, by_segment;  // overlap counts both ways
  for (int r = 0; r < truth.rows; ++r) {
    for (int c = 0; c < truth.cols; ++c) {
      const int s = segments.at<int>(r, c), t = truth.at<int>(r, c);
      if (s > 0) ++segment_size[s];
      if (t > 0) ++truth_size[t];
      if (s > 0 && t > 0) ++by_truth[t][s], ++by_segment[s][t];
    }
  }
  SegmentationScore score;
  score.recall = bestOverlaps(by_truth, truth_size);
  score.precision = bestOverlaps(by_segment, segment_size);
  score.mean_recall = mean(score.recall);
  score.mean_precision = mean(score.precision);
  score.true_rooms = static_cast<int>(truth_size.size());
  score.segments = static_cast<int>(segment_size.size());
  return score;
}

}  // namespace marblebot::planning
