// Every bad world input gets an InputError that names the file and the field.
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "common/input_error.h"
#include "common/world.h"
#include "test/common/world_fixture.h"

namespace marblebot {
namespace {

using BadWorld = testing::TempWorldDir;

// Loads `file` and returns the InputError it must throw.
InputError loadError(const std::string& file) {
  try {
    loadWorld(file);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << file << " loaded without error";
  return InputError("", "", "");
}

TEST_F(BadWorld, MissingYaml) {
  const auto e = loadError(path("nowhere.yaml"));
  testing::expectInputError(e, path("nowhere.yaml"), "", "does not exist");
}

TEST_F(BadWorld, MalformedYaml) {
  const auto file = writeText("bad.yaml", "image: map.png\nresolution: [0.1\norigin: {\n");
  testing::expectInputError(loadError(file), file, "yaml", "parse error at line");
}

TEST_F(BadWorld, MissingImageField) {
  const auto file = writeText("w.yaml", "resolution: 0.1\norigin: [0, 0, 0]\n");
  testing::expectInputError(loadError(file), file, "image", "missing");
}

TEST_F(BadWorld, UnreadableImage) {
  writeText("garbage.png", "this is not a png");
  const auto file = writeText("w.yaml", "image: garbage.png\nresolution: 0.1\norigin: [0, 0, 0]\n");
  testing::expectInputError(loadError(file), file, "image", "cannot read image");
}

TEST_F(BadWorld, ImageThatDoesNotExist) {
  const auto file = writeText("w.yaml", "image: absent.png\nresolution: 0.1\norigin: [0, 0, 0]\n");
  testing::expectInputError(loadError(file), file, "image", "does not exist");
}

TEST_F(BadWorld, NonNumericResolution) {
  writeBoxImage("map.png", 40, 20);
  const auto file = writeText("w.yaml", "image: map.png\nresolution: fine\norigin: [0, 0, 0]\n");
  testing::expectInputError(loadError(file), file, "resolution", "expected a number, got 'fine'");
}

TEST_F(BadWorld, NonPositiveResolution) {
  writeBoxImage("map.png", 40, 20);
  const auto file = writeText("w.yaml", "image: map.png\nresolution: -0.1\norigin: [0, 0, 0]\n");
  testing::expectInputError(loadError(file), file, "resolution", "must be > 0");
}

TEST_F(BadWorld, NonNumericOrigin) {
  writeBoxImage("map.png", 40, 20);
  const auto file = writeText("w.yaml", "image: map.png\nresolution: 0.1\norigin: [0, north, 0]\n");
  testing::expectInputError(loadError(file), file, "origin[1]", "expected a number, got 'north'");
}

TEST_F(BadWorld, OriginOfTheWrongShape) {
  writeBoxImage("map.png", 40, 20);
  const auto file = writeText("w.yaml", "image: map.png\nresolution: 0.1\norigin: 3\n");
  testing::expectInputError(loadError(file), file, "origin", "list of 3 numbers");
}

TEST_F(BadWorld, RoomsImageOfAnotherSize) {
  writeBoxImage("map.png", 40, 20);
  writeRoomsImage("rooms.png", 30, 20, 10);
  const auto file =
      writeText("w.yaml",
                "image: map.png\nresolution: 0.1\norigin: [0, 0, 0]\nrooms: rooms.png\n"
                "robot: {start: [1, 1, 0]}\n");
  testing::expectInputError(loadError(file), file, "rooms", "image is 30x20, the map is 40x20");
}

TEST_F(BadWorld, NegativeMarbleCount) {
  const auto file = writeValidWorld();
  const auto bad = writeText("neg.yaml",
                             "image: map.png\nresolution: 0.1\norigin: [0, 0, 0]\n"
                             "robot: {start: [1, 1, 0]}\nmarbles: {count: -3}\n");
  (void)file;
  testing::expectInputError(loadError(bad), bad, "marbles.count", "must be >= 0, got -3");
}

TEST_F(BadWorld, NegativeMarbleRadius) {
  writeValidWorld();
  const auto bad = writeText("neg.yaml",
                             "image: map.png\nresolution: 0.1\norigin: [0, 0, 0]\n"
                             "robot: {start: [1, 1, 0]}\nmarbles: {radius: -0.5}\n");
  testing::expectInputError(loadError(bad), bad, "marbles.radius", "must be > 0");
}

// Each colour component is checked on its own: one out of 0..255 on either side is refused,
// the bounds themselves are accepted.
TEST_F(BadWorld, AMarbleColourComponentOutOf0To255) {
  writeValidWorld();
  for (const char* colour : {"[300, 0, 0]", "[0, -1, 0]", "[0, 0, 256]"}) {
    const auto bad =
        writeText("colour.yaml", std::string("image: map.png\nresolution: 0.1\norigin: [0, 0, 0]\n"
                                             "robot: {start: [1, 1, 0]}\nmarbles: {colour: ") +
                                     colour + "}\n");
    testing::expectInputError(loadError(bad), bad, "marbles.colour",
                              "components must be in 0..255");
  }
  const auto good = writeText(
      "colour.yaml",
      "image: map.png\nresolution: 0.1\norigin: [0, 0, 0]\n"
      "robot: {start: [1, 1, 0]}\nmarbles: {count: 1, radius: 0.2, colour: [0, 255, 128]}\n");
  EXPECT_EQ(loadWorld(good).marbles.colour[1], 255);
}

TEST_F(BadWorld, MoreMarblesThanFit) {
  writeValidWorld();
  // Two rooms of 1.9 x 1.8 m hold only a handful of 0.4 m marbles.
  const auto bad = writeText("many.yaml",
                             "image: map.png\nresolution: 0.1\norigin: [0, 0, 0]\n"
                             "robot: {start: [0.5, 1, 0]}\n"
                             "marbles: {count: 500, radius: 0.2}\n");
  testing::expectInputError(loadError(bad), bad, "marbles.count", "do not fit in the free space");
}

TEST_F(BadWorld, StartInsideAWall) {
  writeValidWorld();
  const auto bad = writeText("start.yaml",
                             "image: map.png\nresolution: 0.1\norigin: [0, 0, 0]\n"
                             "robot: {start: [2.05, 1, 0]}\nmarbles: {count: 0}\n");
  testing::expectInputError(loadError(bad), bad, "robot.start", "not in free space");
}

TEST_F(BadWorld, SpawnWeightForAnAbsentRoom) {
  const auto file = writeValidWorld();
  (void)file;
  const auto bad = writeText("w2.yaml",
                             "image: map.png\nresolution: 0.1\norigin: [0, 0, 0]\n"
                             "rooms: rooms.png\nrobot: {start: [0.5, 1, 0]}\n"
                             "marbles: {count: 1, spawn_weights: {7: 1.0}}\n");
  testing::expectInputError(loadError(bad), bad, "marbles.spawn_weights.7",
                            "no room with this label");
}

// Room labels are 1..255 (the rooms image's grey levels): 0 and 256 are refused as labels,
// 255 is a label (here of no room, which is the next check).
TEST_F(BadWorld, SpawnWeightLabelsAreOneTo255) {
  writeValidWorld();
  auto error = [&](const std::string& label) {
    const auto bad = writeText("w2.yaml",
                               "image: map.png\nresolution: 0.1\norigin: [0, 0, 0]\n"
                               "rooms: rooms.png\nrobot: {start: [0.5, 1, 0]}\n"
                               "marbles: {count: 1, spawn_weights: {" +
                                   label + ": 1.0}}\n");
    return std::pair{loadError(bad), bad};
  };
  for (const char* label : {"0", "256"}) {
    const auto [e, file] = error(label);
    testing::expectInputError(e, file, std::string("marbles.spawn_weights.") + label,
                              "room label must be 1..255");
  }
  const auto [e, file] = error("255");
  testing::expectInputError(e, file, "marbles.spawn_weights.255", "no room with this label");
}

TEST_F(BadWorld, NegativeSpawnWeight) {
  writeValidWorld();
  const auto bad = writeText("w2.yaml",
                             "image: map.png\nresolution: 0.1\norigin: [0, 0, 0]\n"
                             "rooms: rooms.png\nrobot: {start: [0.5, 1, 0]}\n"
                             "marbles: {count: 1, spawn_weights: {1: -2}}\n");
  testing::expectInputError(loadError(bad), bad, "marbles.spawn_weights.1", "weight must be >= 0");
}

// The command-line face of the same errors: one line on stderr, exit code 2.
TEST_F(BadWorld, ToolExitsWithCodeTwoAndOneLine) {
  writeBoxImage("map.png", 40, 20);
  const auto bad = writeText("w.yaml", "image: map.png\nresolution: fine\norigin: [0, 0, 0]\n");
  const std::string err = path("stderr.txt");
  const std::string cmd =
      std::string(MARBLEBOT_BIN_DIR) + "/marblebot-world " + bad + " 2>" + err + " >/dev/null";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream in(err);
  std::string line, rest;
  std::getline(in, line);
  EXPECT_FALSE(std::getline(in, rest)) << "more than one line: " << rest;
  EXPECT_NE(line.find(bad + ": resolution: expected a number"), std::string::npos) << line;
}

TEST_F(BadWorld, ZeroResolution) {
  writeBoxImage("map.png", 40, 20);
  const auto file = writeText("w.yaml", "image: map.png\nresolution: 0\norigin: [0, 0, 0]\n");
  testing::expectInputError(loadError(file), file, "resolution", "must be > 0");
}

// The bounds themselves are allowed: occupied_thresh 1 and free_thresh equal to it.
TEST_F(BadWorld, ThresholdsAtTheirBoundsAreAccepted) {
  writeBoxImage("map.png", 40, 20);
  const auto file = writeText("w.yaml",
                              "image: map.png\nresolution: 0.1\norigin: [0, 0, 0]\n"
                              "occupied_thresh: 1.0\nfree_thresh: 1.0\n"
                              "robot: {start: [1.0, 1.0, 0]}\nmarbles: {count: 0}\n");
  EXPECT_NO_THROW(loadWorld(file));
}

// Each bound the loader states is inclusive where it says so: on the bound loads, one
// step past it is refused naming the field.
TEST_F(BadWorld, FieldsOnTheirBoundsLoadAndOnePastThemAreRefused) {
  writeValidWorld();
  const std::string base =
      "image: map.png\nresolution: 0.1\norigin: [0, 0, 0]\nrooms: rooms.png\n"
      "robot: {start: [0.5, 1, 0]}\n";
  struct Bound {
    std::string on, past, field;
  };
  const Bound bounds[] = {
      {"marbles: {count: 0}\n", "marbles: {count: -1}\n", "marbles.count"},
      {"marbles: {count: 1, radius: 0.2, spawn_weights: {1: 0, 2: 1}}\n",
       "marbles: {count: 1, radius: 0.2, spawn_weights: {1: -0.001, 2: 1}}\n",
       "marbles.spawn_weights.1"},
      {"occupied_thresh: 0.5\nfree_thresh: 0.5\nmarbles: {count: 0}\n",
       "occupied_thresh: 0.5\nfree_thresh: 0.51\n", "free_thresh"},
      {"occupied_thresh: 1.0\nfree_thresh: 0.2\nmarbles: {count: 0}\n",
       "occupied_thresh: 1.01\nfree_thresh: 0.2\n", "occupied_thresh"},
      {"negate: 0\nmarbles: {count: 0}\n", "negate: 2\n", "negate"},
      {"marbles: {count: 0}\n", "occupied_thresh: 0.65\nfree_thresh: -0.01\n", "free_thresh"},
      {"marbles: {count: 0, radius: 0.001}\n", "marbles: {count: 0, radius: 0}\n",
       "marbles.radius"},
  };
  for (const Bound& b : bounds) {
    const auto on = writeText("on.yaml", base + b.on);
    EXPECT_NO_THROW(loadWorld(on)) << b.on;
    const auto past = writeText("past.yaml", base + b.past);
    EXPECT_EQ(loadError(past).field(), b.field) << b.past;
  }
}

}  // namespace
}  // namespace marblebot
