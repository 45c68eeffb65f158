#include "sim/drive_script.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "common/input_error.h"

namespace marblebot::sim {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

DriveSegment parseItem(const std::string& item, const ScriptSpeeds& speeds) {
  std::istringstream in(item);
  std::string verb, unit, extra;
  double amount = 0.0;
  if (!(in >> verb >> amount >> unit) || (in >> extra)) {
    throw InputError("--script", item, "expected '<verb> <number> <unit>', e.g. 'forward 2 s'");
  }
  if (!std::isfinite(amount)) throw InputError("--script", item, "not a finite number");
  DriveSegment seg;
  seg.text = item;
  if (verb == "forward" || verb == "back" || verb == "backward") {
    const double v = verb == "forward" ? speeds.linear : -speeds.linear;
    if (amount < 0) throw InputError("--script", item, "a distance or time must be >= 0");
    if (unit == "s") {
      seg.duration = amount;
    } else if (unit == "m") {
      seg.duration = amount / speeds.linear;
    } else {
      throw InputError("--script", item, "unit must be s or m");
    }
    seg.command = {v, 0.0};
  } else if (verb == "turn" || verb == "left" || verb == "right") {
    double angle = amount;
    if (unit == "deg") {
      angle *= std::numbers::pi / 180.0;
    } else if (unit != "rad") {
      throw InputError("--script", item, "unit must be deg or rad");
    }
    if (verb == "right") angle = -angle;
    seg.duration = std::fabs(angle) / speeds.angular;
    seg.command = {0.0, angle >= 0 ? speeds.angular : -speeds.angular};
  } else if (verb == "wait" || verb == "stop") {
    if (unit != "s" || amount < 0) throw InputError("--script", item, "expected 'wait N s'");
    seg.duration = amount;
  } else {
    throw InputError("--script", item,
                     "unknown verb '" + verb + "' (forward, back, turn, left, right, wait)");
  }
  return seg;
}

}  // namespace

std::vector<DriveSegment> parseDriveScript(const std::string& script, const ScriptSpeeds& speeds) {
  if (!(speeds.linear > 0) || !(speeds.angular > 0)) {
    throw InputError("--script", "", "speeds must be > 0");
  }
  std::vector<DriveSegment> segments;
  std::stringstream in(script);
  for (std::string item; std::getline(in, item, ',');) {
    item = trim(item);
    if (!item.empty()) segments.push_back(parseItem(item, speeds));
  }
  if (segments.empty()) throw InputError("--script", "", "empty script");
  return segments;
}

DriveCommand scriptCommandAt(const std::vector<DriveSegment>& segments, double elapsed) {
  double start = 0.0;
  for (const auto& seg : segments) {
    // Half-open [start, start + duration), with a nanosecond of slack for tick rounding.
    if (elapsed < start + seg.duration - 1e-9) return seg.command;
    start += seg.duration;
  }
  return {};
}

DriveCommand scriptCommandOver(const std::vector<DriveSegment>& segments, double start,
                               double period) {
  if (!(period > 0)) return scriptCommandAt(segments, start);
  const double end = start + period;
  DriveCommand mean;
  double t = 0.0;
  for (const auto& seg : segments) {
    const double overlap = std::min(end, t + seg.duration) - std::max(start, t);
    if (overlap > 0) {
      mean.linear += seg.command.linear * overlap / period;
      mean.angular += seg.command.angular * overlap / period;
    }
    t += seg.duration;
  }
  return mean;
}

double scriptDuration(const std::vector<DriveSegment>& segments) {
  double total = 0.0;
  for (const auto& seg : segments) total += seg.duration;
  return total;
}

}  // namespace marblebot::sim
