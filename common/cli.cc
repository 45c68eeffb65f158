#include "common/cli.h"

#include <cstdlib>
#include <iostream>

#include "common/input_error.h"
#include "common/log.h"

namespace marblebot {

std::string resolveLcmUrl(const std::string& flag_value) {
  if (!flag_value.empty()) return flag_value;
  if (const char* env = std::getenv("LCM_DEFAULT_URL"); env && *env) return env;
  return kDefaultLcmUrl;
}

void addLcmUrlOption(CLI::App& app, std::string& url) {
  app.add_option(
      "--lcm-url", url,
      std::string("LCM provider URL (default: $LCM_DEFAULT_URL, else ") + kDefaultLcmUrl + ")");
}

int runMain(const std::string& name, CLI::App& app, int argc, char** argv,
            const std::function<int()>& body) {
  setLogName(name);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return kExitOk;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    std::cerr << name << ": " << e.what() << " (see --help)\n";
    return kExitBadInput;
  }
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << name << ": " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << name << ": error: " << e.what() << '\n';
    return kExitFailure;
  }
}

}  // namespace marblebot
