// The layout description behind the project's worlds: what it draws, and the one-line
// InputError naming the file and the field for each kind of bad input.
#include "common/world_layout.h"

#include <gtest/gtest.h>

#include <fstream>

#include "common/input_error.h"
#include "test/common/world_fixture.h"

namespace marblebot {
namespace {

using WorldLayoutFile = testing::TempWorldDir;

// A 6 m x 3 m world at 0.1 m/px: rooms 1 (west, 4 m) and 2 (east, 2 m), one doorway.
const std::string kHeader = "size: [6.0, 3.0]\nresolution: 0.1\nwall_thickness: 0.2\n";
const std::string kRooms =
    "rooms:\n"
    "  - { label: 1, name: west, rect: [0, 0, 4, 3] }\n"
    "  - { label: 2, name: east, rect: [4, 0, 6, 3] }\n";
const std::string kDoor = "doorways:\n  - { rooms: [1, 2], at: 1.5, width: 1.0 }\n";

InputError layoutError(const std::string& file) {
  try {
    parseWorldLayout(file);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << file << " parsed without error";
  return InputError("", "", "");
}

TEST_F(WorldLayoutFile, DrawsRoomsWallsDoorwaysAndObstacles) {
  const auto file = writeText("w.layout.yaml",
                              kHeader + kRooms + kDoor + "obstacles:\n  - [1.0, 1.0, 1.5, 1.5]\n");
  const auto layout = parseWorldLayout(file);
  ASSERT_EQ(layout.width, 60);
  ASSERT_EQ(layout.height, 30);
  const auto drawn = drawWorldLayout(layout);
  ASSERT_EQ(drawn.map.type(), CV_8UC1);
  ASSERT_EQ(drawn.rooms.type(), CV_8UC1);
  const auto map = [&](int col, int row) { return drawn.map.at<std::uint8_t>(row, col); };
  const auto room = [&](int col, int row) { return drawn.rooms.at<std::uint8_t>(row, col); };
  // Outer walls are a whole wall thick (2 px); the shared wall at x = 4 m is columns 39, 40.
  EXPECT_EQ(map(0, 5), 0);
  EXPECT_EQ(map(1, 5), 0);
  EXPECT_EQ(map(2, 5), 255);
  EXPECT_EQ(room(2, 5), 1);
  EXPECT_EQ(map(38, 5), 255);
  EXPECT_EQ(map(39, 5), 0);
  EXPECT_EQ(map(40, 5), 0);
  EXPECT_EQ(map(41, 5), 255);
  EXPECT_EQ(room(41, 5), 2);
  EXPECT_EQ(map(59, 5), 0);
  EXPECT_EQ(map(57, 27), 255);
  EXPECT_EQ(map(57, 28), 0);
  // The doorway: y 1.0..2.0 m = rows 10..19; its west half is room 1's, east half room 2's.
  EXPECT_EQ(map(39, 15), 255);
  EXPECT_EQ(map(40, 15), 255);
  EXPECT_EQ(room(39, 15), 1);
  EXPECT_EQ(room(40, 15), 2);
  EXPECT_EQ(map(39, 9), 0);
  EXPECT_EQ(map(39, 10), 255);
  EXPECT_EQ(map(39, 19), 255);
  EXPECT_EQ(map(39, 20), 0);
  // The obstacle: x 1.0..1.5, y 1.0..1.5 -> columns 10..14, rows 15..19.
  EXPECT_EQ(map(12, 17), 0);
  EXPECT_EQ(room(12, 17), 0);
  EXPECT_EQ(map(9, 17), 255);
  // Labels sit on free cells only.
  EXPECT_EQ(cv::countNonZero((drawn.map == 0) & (drawn.rooms != 0)), 0);
  EXPECT_EQ(cv::countNonZero((drawn.map != 0) & (drawn.rooms == 0)), 0);
}

TEST_F(WorldLayoutFile, HorizontalWallDoorwaySplitsByRows) {
  const auto file =
      writeText("w.layout.yaml", kHeader +
                                     "rooms:\n  - { label: 3, rect: [0, 2, 6, 3] }\n"
                                     "  - { label: 4, rect: [0, 0, 6, 2] }\n"
                                     "doorways:\n  - { rooms: [4, 3], at: 3.0, width: 2.0 }\n");
  const auto layout = parseWorldLayout(file);
  ASSERT_EQ(layout.doorways.size(), 1u);
  EXPECT_EQ(layout.doorways[0].room_a, 3);  // north
  EXPECT_EQ(layout.doorways[0].room_b, 4);
  const auto drawn = drawWorldLayout(layout);
  // Wall y = 2 m is rows 9 and 10; doorway x 2..4 m = columns 20..39.
  EXPECT_EQ(drawn.rooms.at<std::uint8_t>(9, 30), 3);
  EXPECT_EQ(drawn.rooms.at<std::uint8_t>(10, 30), 4);
  EXPECT_EQ(drawn.map.at<std::uint8_t>(9, 19), 0);
  EXPECT_EQ(drawn.map.at<std::uint8_t>(9, 20), 255);
  EXPECT_EQ(drawn.map.at<std::uint8_t>(9, 39), 255);
  EXPECT_EQ(drawn.map.at<std::uint8_t>(9, 40), 0);
}

TEST_F(WorldLayoutFile, MissingFile) {
  testing::expectInputError(layoutError(path("none.layout.yaml")), path("none.layout.yaml"), "",
                            "does not exist");
}

TEST_F(WorldLayoutFile, MalformedYaml) {
  const auto file = writeText("w.layout.yaml", "size: [6, 3\nrooms: {\n");
  testing::expectInputError(layoutError(file), file, "yaml", "parse error at line");
}

TEST_F(WorldLayoutFile, TopLevelNotAMapping) {
  const auto file = writeText("w.layout.yaml", "- 1\n- 2\n");
  testing::expectInputError(layoutError(file), file, "", "mapping");
}

TEST_F(WorldLayoutFile, UnknownField) {
  const auto file = writeText("w.layout.yaml", kHeader + kRooms + "doorway: []\n");
  testing::expectInputError(layoutError(file), file, "doorway", "unknown key");
}

TEST_F(WorldLayoutFile, MissingSize) {
  const auto file = writeText("w.layout.yaml", "resolution: 0.1\nwall_thickness: 0.2\n" + kRooms);
  testing::expectInputError(layoutError(file), file, "size", "missing");
}

TEST_F(WorldLayoutFile, SizeNotTwoNumbers) {
  const auto file =
      writeText("w.layout.yaml", "size: [6]\nresolution: 0.1\nwall_thickness: 0.2\n" + kRooms);
  testing::expectInputError(layoutError(file), file, "size", "list of 2 numbers");
}

TEST_F(WorldLayoutFile, NonPositiveSize) {
  const auto file =
      writeText("w.layout.yaml", "size: [6, -3]\nresolution: 0.1\nwall_thickness: 0.2\n" + kRooms);
  testing::expectInputError(layoutError(file), file, "size", "must be > 0");
}

TEST_F(WorldLayoutFile, NonNumericResolution) {
  const auto file =
      writeText("w.layout.yaml", "size: [6, 3]\nresolution: fine\nwall_thickness: 0.2\n" + kRooms);
  testing::expectInputError(layoutError(file), file, "resolution", "expected a number, got 'fine'");
}

TEST_F(WorldLayoutFile, NonPositiveResolution) {
  const auto file =
      writeText("w.layout.yaml", "size: [6, 3]\nresolution: 0\nwall_thickness: 0.2\n" + kRooms);
  testing::expectInputError(layoutError(file), file, "resolution", "must be > 0");
}

TEST_F(WorldLayoutFile, WallThicknessNotAnEvenNumberOfPixels) {
  const auto file =
      writeText("w.layout.yaml", "size: [6, 3]\nresolution: 0.1\nwall_thickness: 0.3\n" + kRooms);
  testing::expectInputError(layoutError(file), file, "wall_thickness", "even number of pixels");
}

TEST_F(WorldLayoutFile, MissingRooms) {
  const auto file = writeText("w.layout.yaml", kHeader);
  testing::expectInputError(layoutError(file), file, "rooms", "missing");
}

TEST_F(WorldLayoutFile, EmptyRooms) {
  const auto file = writeText("w.layout.yaml", kHeader + "rooms: []\n");
  testing::expectInputError(layoutError(file), file, "rooms", "non-empty list");
}

TEST_F(WorldLayoutFile, RoomLabelOutOfRange) {
  const auto file =
      writeText("w.layout.yaml", kHeader + "rooms:\n  - { label: 256, rect: [0, 0, 6, 3] }\n");
  testing::expectInputError(layoutError(file), file, "rooms[0].label", "1..255");
}

TEST_F(WorldLayoutFile, DuplicateRoomLabel) {
  const auto file = writeText("w.layout.yaml", kHeader +
                                                   "rooms:\n  - { label: 1, rect: [0, 0, 3, 3] }\n"
                                                   "  - { label: 1, rect: [3, 0, 6, 3] }\n");
  testing::expectInputError(layoutError(file), file, "rooms[1].label", "used twice");
}

TEST_F(WorldLayoutFile, UnknownRoomField) {
  const auto file =
      writeText("w.layout.yaml", kHeader + "rooms:\n  - { label: 1, rectangle: [0, 0, 6, 3] }\n");
  testing::expectInputError(layoutError(file), file, "rooms[0].rectangle", "unknown key");
}

TEST_F(WorldLayoutFile, RoomRectBackwards) {
  const auto file =
      writeText("w.layout.yaml", kHeader + "rooms:\n  - { label: 1, rect: [6, 0, 0, 3] }\n");
  testing::expectInputError(layoutError(file), file, "rooms[0].rect", "x0 < x1");
}

TEST_F(WorldLayoutFile, RoomRectNotFourNumbers) {
  const auto file =
      writeText("w.layout.yaml", kHeader + "rooms:\n  - { label: 1, rect: [0, 0, 6] }\n");
  testing::expectInputError(layoutError(file), file, "rooms[0].rect", "list of 4 numbers");
}

TEST_F(WorldLayoutFile, RoomOutsideTheWorld) {
  const auto file =
      writeText("w.layout.yaml", kHeader + "rooms:\n  - { label: 1, rect: [0, 0, 7, 3] }\n");
  testing::expectInputError(layoutError(file), file, "rooms[0].rect", "outside the world");
}

TEST_F(WorldLayoutFile, RoomWithNoFloorInsideItsWalls) {
  const auto file =
      writeText("w.layout.yaml", kHeader + "rooms:\n  - { label: 1, rect: [2, 1, 2.2, 2] }\n");
  testing::expectInputError(layoutError(file), file, "rooms[0].rect", "no floor");
}

TEST_F(WorldLayoutFile, OverlappingRooms) {
  const auto file = writeText("w.layout.yaml", kHeader +
                                                   "rooms:\n  - { label: 1, rect: [0, 0, 4, 3] }\n"
                                                   "  - { label: 2, rect: [3, 0, 6, 3] }\n");
  testing::expectInputError(layoutError(file), file, "rooms[1].rect", "overlaps room 1");
}

TEST_F(WorldLayoutFile, DoorwayToAnUnknownRoom) {
  const auto file = writeText(
      "w.layout.yaml", kHeader + kRooms + "doorways:\n  - { rooms: [1, 7], at: 1.5, width: 1 }\n");
  testing::expectInputError(layoutError(file), file, "doorways[0].rooms[1]",
                            "no room with label 7");
}

TEST_F(WorldLayoutFile, DoorwayFromARoomToItself) {
  const auto file = writeText(
      "w.layout.yaml", kHeader + kRooms + "doorways:\n  - { rooms: [2, 2], at: 1.5, width: 1 }\n");
  testing::expectInputError(layoutError(file), file, "doorways[0].rooms", "two different rooms");
}

TEST_F(WorldLayoutFile, DoorwayRoomsNotTwoLabels) {
  const auto file = writeText(
      "w.layout.yaml", kHeader + kRooms + "doorways:\n  - { rooms: [1], at: 1.5, width: 1 }\n");
  testing::expectInputError(layoutError(file), file, "doorways[0].rooms", "two room labels");
}

TEST_F(WorldLayoutFile, DoorwayBetweenRoomsThatShareNoWall) {
  const auto file =
      writeText("w.layout.yaml", kHeader +
                                     "rooms:\n  - { label: 1, rect: [0, 0, 2, 3] }\n"
                                     "  - { label: 2, rect: [4, 0, 6, 3] }\n"
                                     "doorways:\n  - { rooms: [1, 2], at: 1.5, width: 1 }\n");
  testing::expectInputError(layoutError(file), file, "doorways[0].rooms", "share no wall");
}

// Rooms that touch only at a corner, lie one above the other with a gap, or have their
// walls on one line with no column in common share no wall either, whichever way round they
// are listed.
TEST_F(WorldLayoutFile, RoomsTouchingAtACornerOrApartShareNoWall) {
  // North-east corner to corner; north across a gap; on the same line, columns apart.
  for (const char* second : {"[2, 1.4, 4, 3]", "[0, 2, 2, 3]", "[2.6, 1.4, 4, 3]"}) {
    for (const bool swapped : {false, true}) {
      const std::string a = "  - { label: 1, rect: [0, 0, 2, 1.4] }\n";
      const std::string b = std::string("  - { label: 2, rect: ") + second + " }\n";
      const auto file =
          writeText("w.layout.yaml", kHeader + "rooms:\n" + (swapped ? b + a : a + b) +
                                         "doorways:\n  - { rooms: [1, 2], at: 1, width: 0.5 }\n");
      SCOPED_TRACE(std::string(second) + (swapped ? ", listed second" : ""));
      testing::expectInputError(layoutError(file), file, "doorways[0].rooms", "share no wall");
    }
  }
}

TEST_F(WorldLayoutFile, DoorwayThatDoesNotFitOnTheWall) {
  const auto file = writeText(
      "w.layout.yaml", kHeader + kRooms + "doorways:\n  - { rooms: [1, 2], at: 2.5, width: 1 }\n");
  testing::expectInputError(layoutError(file), file, "doorways[0].at", "does not fit on the wall");
}

// An opening flush with the rooms' floor at either end of the wall fits: the wall's end
// cells are the first ones it may take (y 0.2..2.8 m between the outer walls).
TEST_F(WorldLayoutFile, DoorwayFlushWithEitherEndOfTheWallFits) {
  for (const char* at : {"0.7", "2.3"}) {
    const auto file =
        writeText("w.layout.yaml", kHeader + kRooms + "doorways:\n  - { rooms: [1, 2], at: " + at +
                                       ", width: 1.0 }\n");
    EXPECT_NO_THROW(parseWorldLayout(file)) << "at " << at;
  }
}

TEST_F(WorldLayoutFile, DoorwayWithNonPositiveWidth) {
  const auto file = writeText(
      "w.layout.yaml", kHeader + kRooms + "doorways:\n  - { rooms: [1, 2], at: 1.5, width: 0 }\n");
  testing::expectInputError(layoutError(file), file, "doorways[0].width", "must be > 0");
}

TEST_F(WorldLayoutFile, DoorwayMissingItsPosition) {
  const auto file =
      writeText("w.layout.yaml", kHeader + kRooms + "doorways:\n  - { rooms: [1, 2], width: 1 }\n");
  testing::expectInputError(layoutError(file), file, "doorways[0].at", "missing");
}

TEST_F(WorldLayoutFile, ObstacleNotInsideARoom) {
  const auto file =
      writeText("w.layout.yaml", kHeader + kRooms + "obstacles:\n  - [3.5, 1.0, 4.5, 2.0]\n");
  testing::expectInputError(layoutError(file), file, "obstacles[0]",
                            "not inside the floor of any one room");
}

// The executable turns an InputError into one line on stderr and exit code 2.
TEST_F(WorldLayoutFile, DrawToolExitsWithTwoAndOneLineOnBadInput) {
  const auto file = writeText(
      "w.layout.yaml", kHeader + kRooms + "doorways:\n  - { rooms: [1, 9], at: 1.5, width: 1 }\n");
  const std::string err = path("stderr.txt");
  const std::string cmd = std::string(MARBLEBOT_BIN_DIR) + "/marblebot-draw-world " + file +
                          " --out-dir " + path("") + " 2>" + err + " >/dev/null";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream in(err);
  std::string line, rest;
  std::getline(in, line);
  EXPECT_FALSE(std::getline(in, rest)) << "more than one line: " << rest;
  EXPECT_NE(line.find(file + ": doorways[0].rooms[1]: no room with label 9"), std::string::npos)
      << line;
}

TEST_F(WorldLayoutFile, DrawToolWritesBothImages) {
  const auto file = writeText("tiny.layout.yaml", kHeader + kRooms + kDoor);
  const std::string cmd = std::string(MARBLEBOT_BIN_DIR) + "/marblebot-draw-world " + file +
                          " --out-dir " + path("") + " 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const cv::Mat map = cv::imread(path("tiny.png"), cv::IMREAD_UNCHANGED);
  const cv::Mat rooms = cv::imread(path("tiny_rooms.png"), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(map.type(), CV_8UC1);
  ASSERT_EQ(rooms.type(), CV_8UC1);
  EXPECT_EQ(map.cols, 60);
  EXPECT_EQ(rooms.at<std::uint8_t>(5, 41), 2);
}

TEST_F(WorldLayoutFile, DoorwayWithThreeRooms) {
  const auto file =
      writeText("w.layout.yaml",
                kHeader + kRooms + "doorways:\n  - { rooms: [1, 2, 1], at: 1.5, width: 1 }\n");
  testing::expectInputError(layoutError(file), file, "doorways[0].rooms",
                            "expected two room labels");
}

}  // namespace
}  // namespace marblebot
