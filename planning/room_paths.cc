#include "planning/room_paths.h"

#include <cmath>
#include <limits>
#include <queue>

namespace marblebot::planning {
namespace {

struct Move {
  int dr, dc;
  double length;
};

// The 16 moves; a knight move crosses the two cells beside its segment's midpoint, which
// must be passable too (checked in pathLengthsFrom).
std::vector<Move> sixteenMoves() {
  std::vector<Move> moves;
  for (int dr = -2; dr <= 2; ++dr) {
    for (int dc = -2; dc <= 2; ++dc) {
      const int a = std::abs(dr), b = std::abs(dc);
      const bool step = a + b == 1, diagonal = a == 1 && b == 1, knight = a + b == 3 && a && b;
      if (step || diagonal || knight) moves.push_back({dr, dc, std::hypot(dr, dc)});
    }
  }
  return moves;
}

bool passableAt(const cv::Mat& passable, int r, int c) {
  return r >= 0 && c >= 0 && r < passable.rows && c < passable.cols &&
         passable.at<std::uint8_t>(r, c) != 0;
}

// A move is allowed when its end is passable, and for a diagonal or knight move the cells
// its segment crosses are too (no corner cutting through a wall).
bool moveAllowed(const cv::Mat& passable, int r, int c, const Move& m) {
  if (!passableAt(passable, r + m.dr, c + m.dc)) return false;
  const int a = std::abs(m.dr), b = std::abs(m.dc);
  const int sr = (m.dr > 0) - (m.dr < 0), sc = (m.dc > 0) - (m.dc < 0);
  if (a == 1 && b == 1) {
    return passableAt(passable, r + sr, c) && passableAt(passable, r, c + sc);
  }
  if (a == 2) return passableAt(passable, r + sr, c) && passableAt(passable, r + sr, c + sc);
  if (b == 2) return passableAt(passable, r, c + sc) && passableAt(passable, r + sr, c + sc);
  return true;
}

}  // namespace

cv::Mat passableCells(const cv::Mat& clearance, double radius) {
  cv::Mat mask = clearance >= static_cast<float>(radius);
  mask.setTo(1, mask);
  return mask;
}

std::vector<double> pathLengthsFrom(const cv::Mat& passable, double resolution, Pixel from,
                                    const std::vector<Pixel>& targets) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> out(targets.size(), kInf);
  if (!passableAt(passable, from.row, from.col)) return out;
  static const std::vector<Move> kMoves = sixteenMoves();
  cv::Mat dist(passable.size(), CV_64F, cv::Scalar(kInf));
  cv::Mat is_target(passable.size(), CV_8U, cv::Scalar(0));
  std::size_t open_targets = 0;
  for (const Pixel& t : targets) {
    if (passableAt(passable, t.row, t.col) && !is_target.at<std::uint8_t>(t.row, t.col)) {
      is_target.at<std::uint8_t>(t.row, t.col) = 1;
      ++open_targets;
    }
  }
  struct Node {
    double d;
    int r, c;
    bool operator>(const Node& o) const { return d > o.d; }
  };
  std::priority_queue<Node, std::vector<Node>, std::greater<>> queue;
  dist.at<double>(from.row, from.col) = 0.0;
  queue.push({0.0, from.row, from.col});
  while (!queue.empty() && open_targets > 0) {
    const Node n = queue.top();
    queue.pop();
    if (n.d > dist.at<double>(n.r, n.c)) continue;
    if (is_target.at<std::uint8_t>(n.r, n.c)) {
      is_target.at<std::uint8_t>(n.r, n.c) = 0;
      --open_targets;
    }
    for (const Move& m : kMoves) {
      if (!moveAllowed(passable, n.r, n.c, m)) continue;
      const double d = n.d + m.length;
      double& best = dist.at<double>(n.r + m.dr, n.c + m.dc);
      if (d < best) {
        best = d;
        queue.push({d, n.r + m.dr, n.c + m.dc});
      }
    }
  }
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const Pixel& t = targets[i];
    if (passableAt(passable, t.row, t.col)) out[i] = dist.at<double>(t.row, t.col) * resolution;
  }
  return out;
}

}  // namespace marblebot::planning
