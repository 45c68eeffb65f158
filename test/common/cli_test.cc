// The command-line conventions every executable shares (common/cli): runMain maps --help
// to exit 0 on stdout, a usage error or an InputError to exit 2 and any other exception to
// exit 1, each as one line on stderr prefixed with the program's name; the LCM URL comes
// from the flag, else $LCM_DEFAULT_URL, else the project default.
#include "common/cli.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/input_error.h"

namespace marblebot {
namespace {

struct Outcome {
  int code = -1;
  std::string out, err;
  bool ran = false;
};

// Runs runMain on `args` (program name first) with a tool that has --count and --lcm-url.
Outcome runTool(std::vector<std::string> args, const std::function<int()>& body) {
  CLI::App app("A test tool.");
  app.set_help_all_flag("--help-all", "Every option");
  int count = 0;
  std::string url;
  app.add_option("--count", count, "How many");
  addLcmUrlOption(app, url);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  Outcome o;
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  o.code = runMain("marblebot-test", app, static_cast<int>(argv.size()), argv.data(), [&] {
    o.ran = true;
    return body();
  });
  o.out = ::testing::internal::GetCapturedStdout();
  o.err = ::testing::internal::GetCapturedStderr();
  return o;
}

int ok() { return kExitOk; }

// One line: exactly one newline, at the end.
void expectOneLine(const std::string& text, const std::string& starts) {
  EXPECT_EQ(text.rfind(starts, 0), 0u) << text;
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.find('\n'), text.size() - 1) << text;
}

TEST(RunMain, HelpPrintsUsageOnStdoutAndExits0WithoutRunning) {
  for (const char* flag : {"--help", "-h", "--help-all"}) {
    const Outcome o = runTool({"tool", flag}, ok);
    EXPECT_EQ(o.code, 0) << flag;
    EXPECT_FALSE(o.ran) << flag;
    EXPECT_NE(o.out.find("A test tool."), std::string::npos) << flag;
    EXPECT_NE(o.out.find("--count"), std::string::npos) << flag;
    EXPECT_NE(o.out.find("--lcm-url"), std::string::npos) << flag;
    EXPECT_EQ(o.err, "") << flag;
  }
}

TEST(RunMain, UsageErrorsExit2WithOneLine) {
  for (const std::vector<std::string>& args : {std::vector<std::string>{"tool", "--bogus"},
                                               {"tool", "--count", "many"},
                                               {"tool", "--count"}}) {
    const Outcome o = runTool(args, ok);
    EXPECT_EQ(o.code, kExitBadInput) << args[1];
    EXPECT_FALSE(o.ran);
    expectOneLine(o.err, "marblebot-test: ");
    EXPECT_NE(o.err.find("(see --help)"), std::string::npos) << o.err;
  }
}

TEST(RunMain, TheBodysExitCodeIsReturned) {
  Outcome o = runTool({"tool", "--count", "3"}, ok);
  EXPECT_TRUE(o.ran);
  EXPECT_EQ(o.code, kExitOk);
  EXPECT_EQ(o.err, "");
  o = runTool({"tool"}, [] { return kExitFailure; });
  EXPECT_EQ(o.code, kExitFailure);
}

TEST(RunMain, InputErrorExits2NamingTheFileAndField) {
  const Outcome o = runTool({"tool"}, []() -> int {
    throw InputError("world.yaml", "origin[1]", "expected a number, got 'north'");
  });
  EXPECT_EQ(o.code, kExitBadInput);
  EXPECT_EQ(o.err, "marblebot-test: world.yaml: origin[1]: expected a number, got 'north'\n");
}

TEST(RunMain, OtherFailuresExit1WithOneLine) {
  const Outcome o = runTool({"tool"}, []() -> int { throw std::runtime_error("socket closed"); });
  EXPECT_EQ(o.code, kExitFailure);
  EXPECT_EQ(o.err, "marblebot-test: error: socket closed\n");
}

TEST(LcmUrl, FlagThenEnvironmentThenDefault) {
  const char* saved = std::getenv("LCM_DEFAULT_URL");
  const std::string keep = saved ? saved : "";
  ::setenv("LCM_DEFAULT_URL", "udpm://239.1.2.3:7000?ttl=0", 1);
  EXPECT_EQ(resolveLcmUrl("memq://"), "memq://");
  EXPECT_EQ(resolveLcmUrl(""), "udpm://239.1.2.3:7000?ttl=0");
  ::setenv("LCM_DEFAULT_URL", "", 1);
  EXPECT_EQ(resolveLcmUrl(""), kDefaultLcmUrl) << "an empty variable is no setting";
  ::unsetenv("LCM_DEFAULT_URL");
  EXPECT_EQ(resolveLcmUrl(""), kDefaultLcmUrl);
  EXPECT_EQ(std::string(kDefaultLcmUrl).find("ttl=0"), std::string(kDefaultLcmUrl).size() - 5)
      << "the default never leaves the machine";
  if (saved) ::setenv("LCM_DEFAULT_URL", keep.c_str(), 1);
}

TEST(LcmUrl, TheOptionBindsTheFlag) {
  CLI::App app;
  std::string url;
  addLcmUrlOption(app, url);
  std::vector<std::string> args{"tool", "--lcm-url", "udpm://239.9.9.9:7001?ttl=0"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  app.parse(static_cast<int>(argv.size()), argv.data());
  EXPECT_EQ(url, "udpm://239.9.9.9:7001?ttl=0");
}

}  // namespace
}  // namespace marblebot
