// The building's axes in a sweep: the direction, modulo a quarter turn, that the sweep's wall
// lines share. Most buildings are laid out at right angles (every wall of a grid world is),
// so a block's corner seen in the sweep has its faces along these axes, and a corner model
// with its faces held to them has no free angle (perception/corner_fit.h, alignedCornerSse).
#pragma once

#include <optional>
#include <span>

#include "perception/line_fit.h"

namespace marblebot::perception {

struct BuildingAxesConfig {
  double min_length = 1.0;     // m: lines shorter than this do not vote
  double min_support = 3.0;    // m: the voting lines' total length must reach this
  double min_coherence = 0.9;  // |Σ L e^{4iα}| / Σ L: how well the lines agree on the axes
};

// The unit vector of one axis (the other is its quarter turn), or nullopt when the lines are
// too few or too short, or disagree (a building not laid out at right angles).
std::optional<Vec2> buildingAxis(std::span<const Line> lines, const BuildingAxesConfig& config);

}  // namespace marblebot::perception
