// The shipped control files (engine, config) in the source tree, for the control tests.
#pragma once

#include <string>

namespace marblebot::control::testing {

inline std::string engineFile(const char* name) {
  return std::string(MARBLEBOT_SOURCE_DIR) + "/control/" + name;
}

}  // namespace marblebot::control::testing
