// Automatic room segmentation of an occupancy map, distance-transform based (Bormann,
// Jordan, Li, Hampp, Hägele, "Room segmentation: survey, implementation, and analysis",
// ICRA 2016): sweep a threshold over the free space's distance transform; at each
// threshold the connected parts of "farther from walls than the threshold" are room
// seeds, because doorways and narrow passages vanish first. The threshold that gives the
// most seeds of plausible area wins; its seeds are then grown over the free space by a
// wavefront until they meet (in the doorways).
//
// Bormann scores unfurnished maps; ours have pillars, crates and desks, so small
// free-standing obstacles are erased before the distance transform (max_furniture_area).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "common/grid_map.h"

namespace marblebot::planning {

struct SegmentationParams {
  // The threshold sweep, metres of clearance (distance to the nearest non-free cell).
  // Ties go to the lowest threshold (the largest seeds). Below 0.5 m no part is a room
  // (nor are the reference plan's one-pixel strips outside its outer wall); 8 m is above
  // the half-width of any room here, so the sweep passes every maximum.
  double min_threshold = 0.5;
  double max_threshold = 8.0;
  double threshold_step = 0.05;
  // A seed (the part of a room beyond the threshold) counts as a room when its area lies
  // in [min_seed_area, max_seed_area], m².
  double min_seed_area = 2.0;
  double max_seed_area = 1000.0;
  // Rooms whose grown area (m²) stays below this are merged into the neighbour they share
  // the longest boundary with (slivers left in corners and doorways).
  double min_room_area = 4.0;
  // Free-standing obstacles (connected non-free parts, 8-neighbour, not touching the image
  // border; box-like: filling half their bounding box or more, at most 2.5 times as long
  // as wide, so no stretch of wall between two doorways) up to this area, m², are furniture: the
  // distance transform sees through them, so a pillar does not split its room. They stay walls in
  // the labels.
  double max_furniture_area = 8.0;
};

struct Segmentation {
  cv::Mat labels;          // CV_32S, the grid's size: room 1..rooms, 0 on non-free cells
  int rooms = 0;           // labels are 1..rooms, each non-empty
  double threshold = 0.0;  // m, the winning distance threshold
  int seeds = 0;           // seeds counted at that threshold
  cv::Mat seed_labels;     // CV_32S: those seeds, 1..seeds, before they were grown (0 elsewhere)
};

// Segments the free cells (Cell::kFree) of a grid; unknown counts as wall. Free cells that
// no seed reaches (pockets cut off from every seed) keep label 0.
Segmentation segmentRooms(const GridMap& grid, const SegmentationParams& params = {});

// segmentRooms' first step, on its own for tests: the cells the distance transform counts
// as floor. Those of `free_mask` (CV_8U, non-zero free), and furniture: each 8-connected
// island of non-free cells that touches no image edge, fills at least half its bounding box,
// is at most 2.5 times longer than wide and covers at most max_furniture_area (cells of
// cell_area m²). Returns CV_8U, 1 on furniture, free_mask's values elsewhere.
cv::Mat floorMask(const cv::Mat& free_mask, double cell_area, double max_furniture_area);

// segmentRooms' last step, on its own for tests: merges each room of `labels` (CV_32S,
// 1..count, 0 no room) smaller than min_cells into the neighbour it shares the longest
// 4-neighbour boundary with (the lower label among equals), smallest rooms first; a small
// room with no neighbouring room stays. Then renumbers 1..n by first cell in image order.
// Returns n.
int mergeSmallRooms(cv::Mat& labels, int count, int min_cells);

// Bormann's per-room scores of a segmentation against ground-truth labels (both CV_32S
// or CV_8U, same size; 0 = no room, ignored in both). Recall of a true room: the share of
// it covered by the one segment that overlaps it most; precision of a segment: the share
// of it inside the one true room it overlaps most (the lower label among equals). Averages
// are over rooms (unweighted).
struct SegmentationScore {
  struct Entry {
    int label = 0;
    int best_match = 0;  // the other side's label with the largest overlap, 0 if none
    double value = 0.0;  // recall (truth entry) or precision (segment entry), 0..1
  };
  std::vector<Entry> recall;     // per true room, labels ascending
  std::vector<Entry> precision;  // per segment, labels ascending
  double mean_recall = 0.0;
  double mean_precision = 0.0;
  int true_rooms = 0;
  int segments = 0;
};

SegmentationScore scoreSegmentation(const cv::Mat& segments, const cv::Mat& truth);

}  // namespace marblebot::planning
