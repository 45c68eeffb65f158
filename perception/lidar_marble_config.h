// The lidar marble detector's parameters (perception/lidar_marbles.h; the tests that look
// past a window, perception/corner_context.h, read them too), with the per-sweep facts the
// pipeline sets: the beam height, the noise σ, the building's axes, the sweep's beam count.
#pragma once

#include <optional>

#include "common/geometry.h"

namespace marblebot::perception {

struct LidarMarbleConfig {
  double sphere_radius = 0.5;   // m
  double beam_height = 0.4;     // m above the floor (laser_scan_t::mount_height)
  double noise_sigma = 0.01;    // m, expected range noise
  double rms_base = 0.012;      // m; allowed RMS = rms_base + 1.5 × noise_sigma
  double min_span = 0.8;        // rad (46°), arc angle around the centre
  double kasa_tolerance = 0.5;  // the algebraic (Kåsa) screen: radius within ±50 %
  // The model tests weigh residual sums of squares (SSE) in units of σ² (likelihood ratios
  // with a known noise), so that short far arcs are judged by what their points can tell.
  // Tuned on seeds 1–5 (docs/benchmarks.md, Lidar marbles at σ = 0.03).
  double radius_tolerance = 0.25;     // free-fit radius within ±25 % of the section radius,
  double max_radius_tolerance = 0.5;  // or within ±50 % and (SSE fixed − SSE free) / σ²
  double radius_chi2 = 6.6;           // at most this (χ²₁, 99 %): no clearly other radius
  double line_chi2 = 5.0;             // (SSE line − SSE circle) / σ² at least this
  double corner_chi2 = 6.0;           // (SSE circle − SSE two lines) / σ² at most this
  double right_corner_chi2 = -1.0;    // (SSE right-angled corner − SSE circle) / σ² at
                                      // least this (−inf: off)
  // The building's axes (per sweep, perception/building_axes.h; nullopt: tests 5c, 6c off):
  // a corner with its faces along them has two parameters, as many as the circle. The short
  // and edge bounds were tuned on seeds 1–20 (docs/benchmarks.md, seventh pass).
  std::optional<Vec2> building_axis;  // robot frame, unit
  double aligned_corner_chi2 = -1.0;  // (SSE aligned corner − SSE circle) / σ² at least this
  double aligned_short_chi2 = 0.0;    // ... for a window of at most `aligned_short_points`
  int aligned_short_points = 6;       //     points (0: off), where the other corner tests are weak
  double aligned_edge_chi2 = 3.0;     // ... for a window at the sweep's first or last beam
  int aligned_faces_context = 4;      // points beyond the window's ends for test 6c (0: off)
  double aligned_faces_z = 2.0;       // ... the aligned corner explaining window + context
                                      // below this χ² quantile makes it a block's corner
  int sweep_beams = 0;                // beams in the sweep (per sweep; 0: no window is at its edge)
  int faces_context = 2;  // points beyond each end for the corner-with-faces test (0: off)
  double faces_z = 0.0;   // ... two lines explaining window + context below this χ² quantile
                          // (z-score: 0 = the median) make it a block's corner
  double faces_z_both_sides = 4.0;  // ... the quantile when the context is on both sides
  int short_face_points = 3;  // window end points that, with the 1–2 points beyond them, may
                              // be a wall face cutting the circle (0: off)
  double look_through_base =
      0.02;  // m: look-through depth (+ 3σ); rays within half of it + σ of the edge are not judged
  double wall_cut_base =
      0.03;  // m: a straight run beside the arc is a wall within this + 1.5σ (RMS), and
             // cuts the circle when its line passes this + 2σ inside the section radius
  double wall_cut_margin = 0.1;  // m (+ 3σ): a wall line this far inside the section cuts it
  int wall_run_points = 2;       // window points on a wall line running into it: no marble
  int min_points = 5;            // four noisy points cannot tell a far corner from an arc
  double max_range = 10.0;       // m, from the sensor

  double sectionRadius() const;
  double noiseVariance() const;  // σ² of the model tests, m²
  double allowedRms() const { return rms_base + 1.5 * noise_sigma; }
  // How much worse than the circle the aligned corner must fit a window of `points` points
  // (test 5c): the strictest of the bounds that apply to it, in σ².
  double alignedCornerBound(std::size_t points, bool at_sweep_edge) const;
};

}  // namespace marblebot::perception
