// The chord screen of the lidar marble detector (perception/lidar_marbles.cc): an O(1)
// necessary test on three points of a window, before any fit. For a point P on a circle of
// radius R through A and B, its distance from the chord AB is h = |PA| |PB| / (2R) (the
// triangle's area two ways). With A, B the window's ends and P its middle point, a marble
// arc (R within the band of radii allowed, bulging towards the sensor) has h in
// [|PA||PB| / 2Rmax, |PA||PB| / 2Rmin], give or take the noise of three points. Straight
// walls (h ≈ 0 over a long chord), arcs curving away (room corners seen from inside) and
// tight bends are dropped here. What it can miss: an arc whose middle point is more than
// `slack` off, which the fits would then have had to accept despite it.
#pragma once

#include "common/geometry.h"

namespace marblebot::perception {

// Whether P's distance from the chord AB, on the sensor's side, lies within
// [|PA||PB| / 2 r_max − slack, |PA||PB| / 2 r_min + slack]. False for a chord of length 0.
bool chordFits(const Vec2& a, const Vec2& p, const Vec2& b, const Vec2& sensor, double r_min,
               double r_max, double slack);

}  // namespace marblebot::perception
