// Command-line conventions shared by every executable (DESIGN.md):
// --help, --lcm-url, --config; exit 0 success, 1 runtime failure, 2 bad usage or input.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace marblebot {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

inline constexpr const char* kDefaultLcmUrl = "udpm://239.255.76.67:7667?ttl=0";

// The LCM URL: the flag if given, else $LCM_DEFAULT_URL, else the project default.
std::string resolveLcmUrl(const std::string& flag_value);

// Adds --lcm-url to an app, bound to `url`.
void addLcmUrlOption(CLI::App& app, std::string& url);

// Parses the command line and runs `body`, mapping errors to the exit codes:
// --help prints and returns 0; a usage error or InputError prints one line and returns 2;
// any other exception prints one line and returns 1. Lines are prefixed with `name`.
int runMain(const std::string& name, CLI::App& app, int argc, char** argv,
            const std::function<int()>& body);

}  // namespace marblebot
