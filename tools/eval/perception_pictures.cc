#include "tools/eval/perception_pictures.h"

#include <iomanip>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/plot.h"

namespace marblebot::perception::eval {

void drawScanPicture(const World& world, const Pose2D& pose, const Scan& scan,
                     const std::vector<Line>& lines, const std::vector<LidarMarble>& found,
                     const std::vector<sim::SceneMarble>& truth, const std::string& path) {
  const double scale = 40.0, half = 10.0;  // px per m, half-width in m
  const int size = static_cast<int>(2 * half * scale);
  cv::Mat img(size, size, CV_8UC3, cv::Scalar(255, 255, 255));
  auto px = [&](const Vec2& w) {
    const Vec2 d = w - pose.position();
    return cv::Point(int(size / 2 + d.x() * scale), int(size / 2 - d.y() * scale));
  };
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const Vec2 w = pose.position() + Vec2((x - size / 2) / scale, (size / 2 - y) / scale);
      if (!world.grid.isFree(w)) img.at<cv::Vec3b>(y, x) = cv::Vec3b(170, 170, 170);
    }
  for (const auto& m : truth) cv::circle(img, px(m.position), int(0.49 * scale), {0, 160, 0}, 2);
  for (const ScanPoint& p : scanPoints(scan, pose)) cv::circle(img, px(p.world), 2, {0, 0, 0}, -1);
  for (const Line& l : lines) {
    const Line w = transformLine(l, pose);
    cv::line(img, px(w.p0), px(w.p1), {255, 80, 0}, 2);
  }
  for (const auto& m : found) cv::circle(img, px(m.world), int(0.49 * scale), {0, 0, 255}, 2);
  cv::circle(img, px(pose.position()), 6, {0, 0, 0}, -1);
  cv::line(img, px(pose.position()), px(toParent(pose, Vec2(0.6, 0))), {0, 0, 0}, 2);
  cv::putText(img, "grey walls, black scan, blue lines, green truth, red lidar marbles", {8, 20},
              cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1);
  cv::imwrite(path, img);
}

void drawCameraPicture(const sim::RgbImage& image, const std::vector<CameraMarble>& found,
                       const std::string& path) {
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  cv::resize(bgr, bgr, {}, 2.0, 2.0, cv::INTER_NEAREST);
  for (const auto& m : found) {
    cv::circle(bgr, cv::Point(int(2 * m.u), int(2 * m.v)), int(2 * m.radius_px), {0, 255, 255}, 2);
    std::ostringstream label;
    label << std::fixed << std::setprecision(2) << m.distance << " m";
    cv::putText(bgr, label.str(), cv::Point(int(2 * m.u) - 20, int(2 * (m.v - m.radius_px)) - 4),
                cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 255, 255}, 1);
  }
  cv::imwrite(path, bgr);
}

bool drawScoresChart(const std::string& csv, const std::vector<double>& noises,
                     const std::string& png) {
  std::ostringstream g;
  g << "set title \"perception-eval: pooled ratios (seeds pooled; lower is better for FP rate "
       "and range error)\"\n"
       "set style data histograms; set style histogram clustered gap 1\n"
       "set yrange [0:1.05]; set ylabel \"ratio\"; set key outside top center horizontal\n"
       "set xtics rotate by -45 scale 0 font \",8\"; set bmargin 11; set rmargin 10\n"
       "plot ";
  // One series per σ: the CSV's pooled rows of unit "ratio" at that σ (awk in gnuplot's
  // single-quoted string, where '' is a quote). The CSV writes σ with the stream's default
  // precision, so awk compares numbers, not text.
  for (std::size_t i = 0; i < noises.size(); ++i) {
    g << (i ? ", " : "")
      << "'< awk -F, ''$2 == \"pooled\" && $5 == \"ratio\" && $1 == " << noises[i] << "'' " << csv
      << "' using 4" << (i ? "" : ":xtic(3)") << " title \"sigma " << noises[i] << " m\"";
  }
  g << "\n";
  return plotPng(png, g.str(), "1100,600");
}

}  // namespace marblebot::perception::eval
