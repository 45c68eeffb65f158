// Charts from C++ tools, drawn the project's one way: tools/plot (gnuplot, the project's
// style; docs/architecture.md "Plots"). Pictures over a world map are OpenCV instead
// (common/world_picture.h).
#pragma once

#include <string>

namespace marblebot {

// Draws `png` from gnuplot `commands` (the plot lines; tools/plot sets the terminal, the
// style and the CSV separator) at `size` "W,H" pixels. Returns false, after one log line
// naming the PNG, when tools/plot is not found or gnuplot fails: a missing chart never
// fails the run whose numbers it shows.
bool plotPng(const std::string& png, const std::string& commands,
             const std::string& size = "900,500");

}  // namespace marblebot
