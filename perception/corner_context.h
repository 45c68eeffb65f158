// The lidar marble tests that look past a window (tests 6b and 6c of docs/perception.md):
// a block's corner seen far away has faces that go on beyond the window, where a marble's
// flanking beams leave it. The window and a few points of its segment beyond each end are
// weighed together against a corner model, in units of σ², against a χ² quantile.
#pragma once

#include <cstddef>
#include <optional>
#include <span>

#include "common/geometry.h"
#include "perception/lidar_marble_config.h"

namespace marblebot::perception {

// Points [begin, end) of a segment: a window and its context.
struct WindowContext {
  std::size_t begin = 0;
  std::size_t end = 0;
};

// The window [begin, end) of a segment of `size` points grown by up to `points` on each side
// (as far as the segment goes), or nullopt when fewer than `points` lie beyond it in all: too
// little context to tell.
std::optional<WindowContext> withContext(std::size_t size, std::size_t begin, std::size_t end,
                                         int points);

// The χ² quantile with `dof` degrees of freedom at the standard normal's z-score `z`, by
// Wilson–Hilferty: dof (1 − 2/9dof + z √(2/9dof))³ (within 0.5 % from 3 degrees on).
double chiSquareQuantile(double dof, double z);

// Test 6b: two free straight faces explain the window and up to `faces_context` points of its
// segment beyond each end below the χ² quantile (n − 4 degrees of freedom; `faces_z`, or
// `faces_z_both_sides` when the context lies on both sides).
bool cornerWithFaces(std::span<const Vec2> segment_points, std::size_t begin, std::size_t end,
                     const LidarMarbleConfig& config);

// Test 6c: the corner with its faces along the building's axes explains the window and up to
// `aligned_faces_context` points beyond it below the χ² quantile (n − 2 degrees of freedom,
// `aligned_faces_z`); false when the axes are unknown.
bool alignedCornerWithFaces(std::span<const Vec2> segment_points, std::size_t begin,
                            std::size_t end, const LidarMarbleConfig& config);

}  // namespace marblebot::perception
