// Writes small worlds (YAML + PNG) into a fresh temporary folder for world tests.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "common/input_error.h"

namespace marblebot::testing {

// The error names `file` and `field`, says `words`, and fits on one line.
inline void expectInputError(const InputError& e, const std::string& file, const std::string& field,
                             const std::string& words) {
  EXPECT_EQ(e.source(), file);
  EXPECT_EQ(e.field(), field);
  EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line: " << e.what();
}

class TempWorldDir : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("marblebot_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
            std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // A walled box of w x h pixels, free inside, with an optional inner wall column.
  std::string writeBoxImage(const std::string& name, int w, int h, int wall_col = -1) const {
    cv::Mat image(h, w, CV_8U, cv::Scalar(255));
    cv::rectangle(image, cv::Rect(0, 0, w, h), cv::Scalar(0), 1);
    if (wall_col >= 0) cv::line(image, {wall_col, 0}, {wall_col, h - 1}, cv::Scalar(0));
    cv::imwrite(path(name), image);
    return path(name);
  }

  // Two rooms, labels 1 (left of wall_col) and 2 (right).
  std::string writeRoomsImage(const std::string& name, int w, int h, int wall_col) const {
    cv::Mat image(h, w, CV_8U, cv::Scalar(0));
    image(cv::Rect(1, 1, wall_col - 1, h - 2)).setTo(1);
    image(cv::Rect(wall_col + 1, 1, w - wall_col - 2, h - 2)).setTo(2);
    cv::imwrite(path(name), image);
    return path(name);
  }

  std::string writeText(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
    return path(name);
  }

  // A valid two-room world: 40 x 20 px at 0.1 m/px, start in the left room.
  std::string writeValidWorld(const std::string& extra = "") const {
    writeBoxImage("map.png", 40, 20, 20);
    writeRoomsImage("rooms.png", 40, 20, 20);
    return writeText("world.yaml",
                     "image: map.png\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\n"
                     "occupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n"
                     "rooms: rooms.png\nwall_height: 1.5\nrobot: { start: [0.5, 1.0, 0.0] }\n"
                     "marbles:\n  count: 2\n  radius: 0.2\n  spawn_weights: { 1: 1.0, 2: 3.0 }\n" +
                         extra);
  }

 private:
  std::filesystem::path dir_;
};

}  // namespace marblebot::testing
