// Field-by-field YAML reading (common/yaml_fields): each reader returns the value when it
// is right and otherwise throws an InputError naming the file and the field, on one line.
#include "common/yaml_fields.h"

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "test/common/world_fixture.h"

namespace marblebot {
namespace {

using testing::expectInputError;

// The InputError `read` throws (a test failure if it throws none).
template <typename Read>
InputError errorOf(Read read) {
  try {
    read();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", "", "");
}

class YamlFields : public testing::TempWorldDir {};

TEST_F(YamlFields, ParsesAMappingAndNamesTheFileOnEveryFailure) {
  const std::string good = writeText("good.yaml", "a: 1\nb: [2, 3]\n");
  const YAML::Node root = parseYamlFile(good);
  EXPECT_EQ(root["a"].as<int>(), 1);

  const std::string missing = path("absent.yaml");
  expectInputError(errorOf([&] { parseYamlFile(missing); }), missing, "", "does not exist");
  const std::string list = writeText("list.yaml", "- 1\n- 2\n");
  expectInputError(errorOf([&] { parseYamlFile(list); }), list, "", "mapping");
  const std::string broken = writeText("broken.yaml", "a: 1\nb: [2, 3\n");
  const InputError e = errorOf([&] { parseYamlFile(broken); });
  expectInputError(e, broken, "yaml", "parse error at line");
}

TEST(YamlFieldsRead, NumbersAreFiniteScalars) {
  const YAML::Node n =
      YAML::Load("{x: 2.5, neg: -3, word: north, inf: .inf, list: [1], nan: .nan}");
  EXPECT_EQ(readNumber(n["x"], "f.yaml", "x"), 2.5);
  EXPECT_EQ(readNumber(n["neg"], "f.yaml", "neg"), -3.0);
  expectInputError(errorOf([&] { readNumber(n["absent"], "f.yaml", "absent"); }), "f.yaml",
                   "absent", "missing");
  expectInputError(errorOf([&] { readNumber(n["word"], "f.yaml", "word"); }), "f.yaml", "word",
                   "expected a number, got 'north'");
  expectInputError(errorOf([&] { readNumber(n["inf"], "f.yaml", "inf"); }), "f.yaml", "inf",
                   "finite");
  expectInputError(errorOf([&] { readNumber(n["nan"], "f.yaml", "nan"); }), "f.yaml", "nan",
                   "finite");
  expectInputError(errorOf([&] { readNumber(n["list"], "f.yaml", "list"); }), "f.yaml", "list",
                   "expected a number");
}

TEST(YamlFieldsRead, IntegersAreWholeAndBounded) {
  const YAML::Node n =
      YAML::Load("{i: 7, neg: -4, big: 1000000000, half: 2.5, huge: 3e9, nhuge: -3e9}");
  EXPECT_EQ(readInt(n["i"], "f.yaml", "i"), 7);
  EXPECT_EQ(readInt(n["neg"], "f.yaml", "neg"), -4);
  EXPECT_EQ(readInt(n["big"], "f.yaml", "big"), 1000000000) << "the bound itself is allowed";
  expectInputError(errorOf([&] { readInt(n["half"], "f.yaml", "half"); }), "f.yaml", "half",
                   "expected an integer, got '2.5'");
  expectInputError(errorOf([&] { readInt(n["huge"], "f.yaml", "huge"); }), "f.yaml", "huge",
                   "integer");
  expectInputError(errorOf([&] { readInt(n["nhuge"], "f.yaml", "nhuge"); }), "f.yaml", "nhuge",
                   "integer");
}

TEST(YamlFieldsRead, ListsHaveTheRightLengthAndNameTheBadElement) {
  const YAML::Node n = YAML::Load("{xy: [1.5, -2], three: [1, 2, 3], bad: [1, east], scalar: 4}");
  EXPECT_EQ(readNumbers(n["xy"], "w.yaml", "xy", 2), (std::vector<double>{1.5, -2.0}));
  EXPECT_EQ(readNumbers(n["three"], "w.yaml", "three", 3).size(), 3u);
  expectInputError(errorOf([&] { readNumbers(n["three"], "w.yaml", "three", 2); }), "w.yaml",
                   "three", "expected a list of 2 numbers");
  expectInputError(errorOf([&] { readNumbers(n["scalar"], "w.yaml", "scalar", 1); }), "w.yaml",
                   "scalar", "list");
  expectInputError(errorOf([&] { readNumbers(n["none"], "w.yaml", "none", 2); }), "w.yaml", "none",
                   "missing");
  expectInputError(errorOf([&] { readNumbers(n["bad"], "w.yaml", "bad", 2); }), "w.yaml", "bad[1]",
                   "got 'east'");
}

TEST(YamlFieldsRead, StringsAreNonEmptyScalars) {
  const YAML::Node n = YAML::Load("{image: map.png, empty: '', list: [a]}");
  EXPECT_EQ(readString(n["image"], "w.yaml", "image"), "map.png");
  expectInputError(errorOf([&] { readString(n["empty"], "w.yaml", "empty"); }), "w.yaml", "empty",
                   "expected");
  expectInputError(errorOf([&] { readString(n["list"], "w.yaml", "list"); }), "w.yaml", "list",
                   "expected");
  expectInputError(errorOf([&] { readString(n["none"], "w.yaml", "none"); }), "w.yaml", "none",
                   "expected");
}

TEST(YamlFieldsRead, UnknownKeysAreNamedWithTheirPrefix) {
  const YAML::Node n = YAML::Load("{start: 1, goal: 2}");
  EXPECT_NO_THROW(rejectUnknownKeys(n, {"start", "goal", "other"}, "r.yaml", "robot."));
  expectInputError(errorOf([&] { rejectUnknownKeys(n, {"start"}, "r.yaml", "robot."); }), "r.yaml",
                   "robot.goal", "unknown key");
}

}  // namespace
}  // namespace marblebot
