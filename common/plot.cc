#include "common/plot.h"

#include <sys/wait.h>

#include <cstdio>

#include "common/data_path.h"
#include "common/log.h"

namespace marblebot {

namespace {

// Single quotes for sh: 'it'\''s'.
std::string shellQuoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

bool plotPng(const std::string& png, const std::string& commands, const std::string& size) {
  // tools/plot beside the build (data_path.h's rule: <exe>/../../tools/plot in a build tree).
  const auto script = findDataFile("tools/plot");
  if (!script) {
    logWarn("plot: ", png, ": tools/plot not found (searched the data folders): no chart");
    return false;
  }
  const std::string command =
      shellQuoted(*script) + " " + shellQuoted(png) + " --size " + shellQuoted(size);
  FILE* pipe = popen(command.c_str(), "w");
  if (pipe == nullptr) {
    logWarn("plot: ", png, ": cannot run ", *script);
    return false;
  }
  std::fwrite(commands.data(), 1, commands.size(), pipe);
  const int status = pclose(pipe);
  // tools/plot has said why on stderr when it fails.
  return status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace marblebot
