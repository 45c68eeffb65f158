// marblebot-rooms end to end: outputs, exit codes 0/1/2 and one-line errors.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "test/common/world_fixture.h"

namespace marblebot::planning {
namespace {

class RoomsTool : public marblebot::testing::TempWorldDir {
 protected:
  // Runs the tool; returns its exit code, stdout and stderr in out_ / err_.
  int run(const std::string& args) {
    const std::string cmd = std::string(MARBLEBOT_BIN_DIR) + "/marblebot-rooms " + args + " >" +
                            path("out.txt") + " 2>" + path("err.txt");
    const int status = std::system(cmd.c_str());
    out_ = read(path("out.txt"));
    err_ = read(path("err.txt"));
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  static std::string read(const std::string& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static std::string world(const std::string& name) {
    return std::string(MARBLEBOT_SOURCE_DIR) + "/worlds/" + name + ".yaml";
  }
  std::string out_, err_;
};

TEST_F(RoomsTool, WritesCsvJsonAndPicture) {
  ASSERT_EQ(run(world("fiveroom") + " --csv " + path("d.csv") + " --json " + path("g.json") +
                " --picture " + path("p.png")),
            0)
      << err_;
  EXPECT_NE(out_.find("rooms       5 from the label image"), std::string::npos) << out_;
  // Without --segment and --score the tool neither segments nor scores.
  EXPECT_EQ(out_.find("segmentation (threshold"), std::string::npos) << out_;
  EXPECT_EQ(out_.find("score "), std::string::npos) << out_;
  const auto j = nlohmann::json::parse(read(path("g.json")));
  EXPECT_EQ(j["start"], 3);
  EXPECT_EQ(j["edges"].size(), 4u);
  EXPECT_EQ(read(path("d.csv")).rfind("room,1,2,3,4,5\n", 0), 0u);
  EXPECT_EQ(read(path("d_rooms.csv")).rfind("label,area_m2", 0), 0u);
  const cv::Mat picture = cv::imread(path("p.png"));
  EXPECT_FALSE(picture.empty());
}

TEST_F(RoomsTool, ScorePrintsRecallAndPrecision) {
  ASSERT_EQ(run(world("smallworld") + " --score"), 0) << err_;
  EXPECT_NE(out_.find("score       2 segments for 2 rooms: recall 100.0 %, precision 100.0 %"),
            std::string::npos)
      << out_;
}

TEST_F(RoomsTool, HelpIsExitZero) {
  EXPECT_EQ(run("--help"), 0);
  EXPECT_NE(out_.find("--segment"), std::string::npos);
}

TEST_F(RoomsTool, BadInputIsOneLineAndExitTwo) {
  const auto one_line = [&] { EXPECT_EQ(std::count(err_.begin(), err_.end(), '\n'), 1) << err_; };
  EXPECT_EQ(run(path("missing.yaml")), 2);
  EXPECT_NE(err_.find("missing.yaml"), std::string::npos) << err_;
  one_line();
  EXPECT_EQ(run(""), 2);  // no world
  one_line();
  EXPECT_EQ(run(world("fiveroom") + " --no-such-flag"), 2);
  one_line();
  EXPECT_EQ(run(world("fiveroom") + " --robot-radius -1"), 2);
  one_line();
  // A bare floor plan has no labels to score against.
  writeBoxImage("plan.png", 60, 40);
  EXPECT_EQ(run(path("plan.png") + " --score"), 2);
  EXPECT_NE(err_.find("plan.png: rooms:"), std::string::npos) << err_;
  one_line();
}

TEST_F(RoomsTool, AnUnwritableOutputIsExitOne) {
  EXPECT_EQ(run(world("smallworld") + " --json " + path("no/such/dir/g.json")), 1);
  EXPECT_NE(err_.find("g.json"), std::string::npos) << err_;
}

}  // namespace
}  // namespace marblebot::planning
