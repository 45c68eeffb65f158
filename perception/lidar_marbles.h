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
//    sweep's walls, perception/building_axes.h) fits no better than the circle less σ²,
//    in a window of at most 6 points no better than the circle, and at the sweep's first
//    or last beam clearly worse,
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

#include <span>
#include <string>
#include <vector>

#include "perception/circle_fit.h"
#include "perception/lidar_marble_config.h"
#include "perception/scan_points.h"

namespace marblebot::perception {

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
