// A bad .fll is a one-line InputError naming the file and FuzzyLite's reason, from the
// library and, with exit code 2, from the node.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>

#include "common/input_error.h"
#include "control/controller.h"
#include "test/control/engine_file.h"

namespace marblebot::control {
namespace {

namespace fs = std::filesystem;

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

struct BadEngine : ::testing::Test {
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("marblebot_bad_fll_" + std::to_string(::getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }

  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir / name).string();
    std::ofstream(path) << text;
    return path;
  }
  // The shipped engine with `from` replaced by `to` (each must change the text).
  std::string variant(const std::string& name, const std::string& from, const std::string& to) {
    std::string text = readFile(testing::engineFile("obstacle_goal.fll"));
    const std::string changed = std::regex_replace(text, std::regex(from), to);
    EXPECT_TRUE(changed != text) << "the variant must differ from the shipped engine: " << from;
    return write(name, changed);
  }
  // The InputError's message, or "" when loading succeeded.
  static std::string loadError(const std::string& path) {
    ControllerConfig c;
    c.engine_path = path;
    try {
      FuzzyController controller(c);
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), path);
      const std::string what = e.what();
      EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
      EXPECT_EQ(what.rfind(path, 0), 0u) << "starts with the file: " << what;
      return what;
    }
    return "";
  }
  fs::path dir;
};

TEST_F(BadEngine, MissingFile) {
  const std::string msg = loadError((dir / "absent.fll").string());
  EXPECT_NE(msg.find("no such file"), std::string::npos) << msg;
}

TEST_F(BadEngine, SyntaxError) {
  const std::string path =
      variant("syntax.fll", "term: blocked Ramp 0.950 0.450", "term: blocked Rampe 0.950 0.450");
  const std::string msg = loadError(path);
  EXPECT_NE(msg.find("FuzzyLite cannot parse"), std::string::npos) << msg;
  EXPECT_NE(msg.find("Rampe"), std::string::npos) << "FuzzyLite's reason: " << msg;
}

TEST_F(BadEngine, TermWithoutParameters) {
  const std::string path =
      variant("params.fll", "term: blocked Ramp 0.950 0.450", "term: blocked Ramp");
  const std::string msg = loadError(path);
  EXPECT_NE(msg.find("InputVariable: front: term blocked"), std::string::npos) << msg;
}

TEST_F(BadEngine, UnknownTermInARule) {
  const std::string path = variant("rule.fll", "then linear is fast", "then linear is warp_speed");
  const std::string msg = loadError(path);
  EXPECT_FALSE(msg.empty());
  EXPECT_NE(msg.find("warp_speed"), std::string::npos) << msg;
}

TEST_F(BadEngine, EmptyRuleBlocksAreNotReady) {
  const std::string path = variant("norules.fll", "\\s*rule: [^\\n]*", "");
  const std::string msg = loadError(path);
  EXPECT_NE(msg.find("not ready"), std::string::npos) << msg;
  EXPECT_NE(msg.find("rule"), std::string::npos) << msg;
}

TEST_F(BadEngine, MissingInputVariableIsNotReady) {
  // Without the marble input, the rules that use it no longer parse; and an engine
  // lacking an input the controller feeds is refused by name.
  const std::string path = write("noinput.fll", R"(Engine: tiny
InputVariable: front
  range: 0.000 5.000
  term: blocked Ramp 0.950 0.450
OutputVariable: linear
  range: 0.000 1.200
  defuzzifier: WeightedAverage TakagiSugeno
  default: 0.000
  term: stop Constant 0.000
OutputVariable: angular
  range: -2.000 2.000
  defuzzifier: WeightedAverage TakagiSugeno
  default: 0.000
  term: zero Constant 0.000
RuleBlock: r
  conjunction: Minimum
  disjunction: Maximum
  activation: General
  rule: if front is blocked then linear is stop
)");
  const std::string msg = loadError(path);
  EXPECT_NE(msg.find("InputVariable: obstacle_distance: missing"), std::string::npos) << msg;
}

TEST_F(BadEngine, OutputWithoutDefuzzifierIsNotReady) {
  const std::string path = variant("nodefuzz.fll",
                                   "defuzzifier: WeightedAverage TakagiSugeno\\n  default: 0.000\\n"
                                   "  lock-previous: false\\n  term: stop",
                                   "default: 0.000\n  lock-previous: false\n  term: stop");
  const std::string msg = loadError(path);
  EXPECT_NE(msg.find("not ready"), std::string::npos) << msg;
  EXPECT_NE(msg.find("defuzzifier"), std::string::npos) << msg;
}

// The node prints that line and exits with 2.
TEST_F(BadEngine, NodeExitsWithTwoAndOneLine) {
  const std::string path = write("garbage.fll", "this is not an engine\n");
  const std::string cmd = std::string(MARBLEBOT_BIN_DIR) +
                          "/marblebot-control --lcm-url memq:// --engine '" + path + "' 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  std::array<char, 512> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int status = ::pclose(pipe);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  EXPECT_NE(out.find(path), std::string::npos) << out;
  EXPECT_NE(out.find("FuzzyLite"), std::string::npos) << out;
}

}  // namespace
}  // namespace marblebot::control
