#include "common/log.h"

#include <cstdlib>
#include <mutex>

namespace marblebot {
namespace {

LogLevel thresholdFromEnvironment() {
  const char* env = std::getenv("MARBLEBOT_LOG");
  const std::string value = env ? env : "";
  if (value == "debug") return LogLevel::kDebug;
  if (value == "warn") return LogLevel::kWarn;
  if (value == "error") return LogLevel::kError;
  return LogLevel::kInfo;
}

LogLevel& threshold() {
  static LogLevel level = thresholdFromEnvironment();
  return level;
}

std::string& name() {
  static std::string n = "marblebot";
  return n;
}

}  // namespace

LogLevel logThreshold() { return threshold(); }
void setLogThreshold(LogLevel level) { threshold() = level; }
void setLogName(std::string n) { name() = std::move(n); }

void logLine(LogLevel level, std::string_view message) {
  static std::mutex mutex;
  const char* tag = level == LogLevel::kWarn    ? " warning: "
                    : level == LogLevel::kError ? " error: "
                    : level == LogLevel::kDebug ? " debug: "
                                                : ": ";
  std::lock_guard lock(mutex);
  std::cerr << name() << tag << message << '\n';
}

}  // namespace marblebot
