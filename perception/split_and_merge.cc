#include "perception/split_and_merge.h"

#include <cmath>

namespace marblebot::perception {
namespace {

struct Piece {
  std::size_t begin = 0;
  std::size_t end = 0;  // exclusive
};

// The index of the point farthest from the chord of [begin, end), and that distance.
std::pair<std::size_t, double> farthestFromChord(std::span<const Vec2> points, Piece piece) {
  const Vec2& a = points[piece.begin];
  const Vec2& b = points[piece.end - 1];
  Vec2 dir = b - a;
  const double length = dir.norm();
  std::pair<std::size_t, double> best{piece.begin, 0.0};
  for (std::size_t i = piece.begin + 1; i + 1 < piece.end; ++i) {
    const Vec2 d = points[i] - a;
    const double dist =
        length > 1e-9 ? std::abs(dir.x() * d.y() - dir.y() * d.x()) / length : d.norm();
    if (dist > best.second) best = {i, dist};
  }
  return best;
}

void split(std::span<const Vec2> points, Piece piece, double tolerance, std::vector<Piece>* out) {
  if (piece.end - piece.begin < 3) {
    out->push_back(piece);
    return;
  }
  const auto [index, distance] = farthestFromChord(points, piece);
  if (distance <= tolerance) {
    out->push_back(piece);
    return;
  }
  // The split point is the corner: it ends the first piece and starts the second.
  split(points, {piece.begin, index + 1}, tolerance, out);
  split(points, {index, piece.end}, tolerance, out);
}

double maxResidual(std::span<const Vec2> points, const Line& line) {
  double worst = 0.0;
  for (const Vec2& p : points) worst = std::max(worst, std::abs(line.distance(p)));
  return worst;
}

}  // namespace

std::vector<Line> splitAndMerge(std::span<const Vec2> points, const LineConfig& config) {
  std::vector<Line> lines;
  if (points.size() < 2) return lines;
  const double tolerance = config.distanceTolerance();
  std::vector<Piece> pieces;
  split(points, {0, points.size()}, tolerance, &pieces);

  // Merge neighbours (sharing their split point) whose union is still one line.
  std::vector<Piece> merged;
  for (const Piece& piece : pieces) {
    if (!merged.empty() && merged.back().end >= piece.begin) {
      Piece& last = merged.back();
      const auto a = fitLine(points.subspan(last.begin, last.end - last.begin));
      const auto b = fitLine(points.subspan(piece.begin, piece.end - piece.begin));
      const Piece both{last.begin, piece.end};
      const auto span = points.subspan(both.begin, both.end - both.begin);
      if (directionDiff(a.alpha, b.alpha) < config.merge_alpha &&
          maxResidual(span, fitLine(span)) <= tolerance) {
        last = both;
        continue;
      }
    }
    merged.push_back(piece);
  }

  for (const Piece& piece : merged) {
    // A shared corner point belongs to the piece it fits better: drop it from both ends
    // when the piece is long enough, so corners do not bend the fits.
    Piece inner = piece;
    if (inner.end - inner.begin > 6) {
      ++inner.begin;
      --inner.end;
    }
    const Line line = fitLine(points.subspan(inner.begin, inner.end - inner.begin));
    if (acceptLine(line, config)) lines.push_back(line);
  }
  return lines;
}

std::vector<Line> splitAndMerge(const std::vector<Segment>& segments, const LineConfig& config) {
  std::vector<Line> lines;
  for (const Segment& segment : segments) {
    const std::vector<Vec2> points = robotPoints(segment);
    for (const Line& line : splitAndMerge(std::span<const Vec2>(points), config)) {
      lines.push_back(line);
    }
  }
  return lines;
}

}  // namespace marblebot::perception
