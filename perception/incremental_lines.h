// The seed's incremental line extraction (report §3.2.1): start a line from the first
// points of a segment, add the next point, refit by total least squares, and keep the
// point while the line model stays within θmax of the previous one; otherwise put the
// point back, return the line and start the next one from the following points.
//
// Two additions make it usable with range noise, both documented in docs/perception.md:
// the starting window has `seed_points` points instead of 2 (two noisy points give an
// arbitrary direction), a new point must lie within the distance tolerance of the current
// line, and the θmax bound is widened by `theta_sigmas` standard errors of α (with
// theta_sigmas = 0 and noise-free data this is exactly the seed's rule).
#pragma once

#include <span>
#include <vector>

#include "perception/line_extraction.h"

namespace marblebot::perception {

// Lines of one segment of ordered points (robot frame).
std::vector<Line> incrementalLines(std::span<const Vec2> points, const LineConfig& config);

// Lines of every segment.
std::vector<Line> incrementalLines(const std::vector<Segment>& segments, const LineConfig& config);

}  // namespace marblebot::perception
