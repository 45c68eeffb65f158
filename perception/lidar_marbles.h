// Marbles in a lidar sweep. A marble is a sphere resting on the floor; the scan plane cuts
// it in a circle of the section radius sqrt(R² − (h − R)²) (R = 0.5 m, h = 0.4 m ⇒ 0.49 m).
// For every window of consecutive points inside a segment whose chord fits the section,
// O(1) screens come first (the chord test h = |PA||PB| / 2R on its ends and middle point,
// the Kåsa fit from running sums, and an exact lower bound on the RMS of any circle of the
// section radius from Kåsa's algebraic residual; see lidar_marbles.cc), then the arc is
// fitted (Gauss–Newton, free radius, then the radius held at the section radius) and
// accepted only when
//  - the free-radius fit agrees with the section radius (or is not significantly better),
//  - the residual is small,
//  - the circle bulges towards the sensor (its centre lies beyond the arc), which rejects
//    room corners seen from inside,
//  - the arc spans enough angle around the centre (a flat piece of wall is no arc),
//  - a circle explains the points significantly better than a straight line, and two lines
//    meeting at a corner do not explain them significantly better than the circle (sums of
//    squares in units of σ²: the tests weigh what the points can tell at this noise),
//  - a right-angled corner with its faces along the building's axes (known from the
//    sweep's walls, perception/building_axes.h) fits no better than the circle, and at
//    the sweep's first or last beam clearly worse,
//  - two straight faces do not explain the window with two points beyond each end, nor
//    the aligned corner with four (a block's corner seen far away, its faces going on
//    past the window),
//  - no other beam of the sweep sees through the circle (crosses it well inside its edge
//    and returns from behind it, or not at all), which rejects wall corners the tests
//    above let pass, and
//  - no straight wall beside the window runs on into it (its line crossing the circle and
//    the window's end points on it: a wall face joined to a corner or to what lies beyond).
// Windows are grown from each start to the longest that passes, then the best
// non-overlapping windows win. A marble touching a wall is found because the window that
// covers just the arc passes, whatever the wall beside it does.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "perception/circle_fit.h"
#include "perception/scan_points.h"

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
  // a corner with its faces along them has two parameters, as many as the circle.
  std::optional<Vec2> building_axis;  // robot frame, unit
  double aligned_corner_chi2 = -1.0;  // (SSE aligned corner − SSE circle) / σ² at least this
  double aligned_edge_chi2 = 2.0;     // ... for a window at the sweep's first or last beam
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
};

struct LidarMarble {
  Vec2 robot;                   // centre, robot frame
  Vec2 world;                   // centre, world frame
  double range = 0.0;           // from the robot centre, m
  double bearing = 0.0;         // from the robot heading, rad
  double section_radius = 0.0;  // free-fit radius of the arc, m
  double sphere_radius = 0.0;   // implied sphere radius, m
  double rms = 0.0;
  int first_beam = 0;  // beams of the arc (inclusive)
  int last_beam = 0;
  int npoints = 0;
};

// Marbles found in the segments; `robot` is the robot pose in the world; `open_angles`
// are the sensor-frame angles of the sweep's beams with no return (see noReturnAngles).
std::vector<LidarMarble> detectLidarMarbles(const std::vector<Segment>& segments,
                                            const Vec2& sensor_in_robot, const Pose2D& robot,
                                            const LidarMarbleConfig& config,
                                            std::span<const double> open_angles = {});

// Which acceptance test a window of points (robot frame) fails, or "accepted"; for the
// evaluation's diagnostics.
std::string explainArc(std::span<const Vec2> points, const Vec2& sensor_in_robot,
                       const LidarMarbleConfig& config);

}  // namespace marblebot::perception
