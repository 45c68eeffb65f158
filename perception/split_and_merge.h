// Split-and-merge line extraction (Pavlidis & Horowitz; Nguyen et al. 2005's winner):
// split a segment recursively at the point farthest from the chord between its ends while
// that distance exceeds the tolerance, fit each piece by total least squares, then merge
// neighbouring pieces whose union still fits within the tolerance.
#pragma once

#include <span>
#include <vector>

#include "perception/line_extraction.h"

namespace marblebot::perception {

std::vector<Line> splitAndMerge(std::span<const Vec2> points, const LineConfig& config);

std::vector<Line> splitAndMerge(const std::vector<Segment>& segments, const LineConfig& config);

}  // namespace marblebot::perception
