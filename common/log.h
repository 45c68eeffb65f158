// Logging: one line per event on stderr, prefixed with the node name.
#pragma once

#include <iostream>
#include <sstream>
#include <string>
#include <string_view>

namespace marblebot {

enum class LogLevel { kDebug = 0, kInfo = 1, kWarn = 2, kError = 3 };

// The process-wide threshold; kInfo unless MARBLEBOT_LOG=debug|info|warn|error says otherwise.
LogLevel logThreshold();
void setLogThreshold(LogLevel level);
// The name that prefixes every line ("marblebot-sim"); set once at start.
void setLogName(std::string name);
void logLine(LogLevel level, std::string_view message);

template <class... Args>
void logAt(LogLevel level, const Args&... args) {
  if (level < logThreshold()) return;
  std::ostringstream out;
  (out << ... << args);
  logLine(level, out.str());
}
template <class... Args>
void logInfo(const Args&... args) {
  logAt(LogLevel::kInfo, args...);
}
template <class... Args>
void logWarn(const Args&... args) {
  logAt(LogLevel::kWarn, args...);
}
template <class... Args>
void logError(const Args&... args) {
  logAt(LogLevel::kError, args...);
}
template <class... Args>
void logDebug(const Args&... args) {
  logAt(LogLevel::kDebug, args...);
}

}  // namespace marblebot
