// A scripted drive, e.g. "forward 2 s, turn 90 deg, forward 3 m, wait 1 s": a list of
// constant (linear, angular) segments played back on simulation time. Used by
// marblebot-smoke-drive to exercise the sim without the rest of the stack.
#pragma once

#include <string>
#include <vector>

#include "sim/drive.h"

namespace marblebot::sim {

struct DriveSegment {
  DriveCommand command;
  double duration = 0.0;  // s
  std::string text;       // the item it came from
};

struct ScriptSpeeds {
  double linear = 0.5;   // m/s for forward/back
  double angular = 0.5;  // rad/s for turns
};

// Items separated by commas:
//   forward|back N s|m      straight at `linear` for N seconds or N metres
//   turn|left N deg|rad     on the spot counter-clockwise (negative N: clockwise)
//   right N deg|rad         on the spot clockwise
//   wait|stop N s           stand still
// Throws InputError("--script", item, why) on anything else.
std::vector<DriveSegment> parseDriveScript(const std::string& script, const ScriptSpeeds& speeds);

// The command `elapsed` seconds into the script; a stop after its end.
DriveCommand scriptCommandAt(const std::vector<DriveSegment>& segments, double elapsed);
double scriptDuration(const std::vector<DriveSegment>& segments);

// The script's mean command over [start, start + period): what to hold for one control
// period so that the distances and angles come out right although segments do not end
// on tick boundaries (a 90° turn at 0.5 rad/s lasts 3.14 s, not 3.1 or 3.2).
DriveCommand scriptCommandOver(const std::vector<DriveSegment>& segments, double start,
                               double period);

}  // namespace marblebot::sim
