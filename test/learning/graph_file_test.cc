// Room graph files: the seed's examples load; every bad input is one InputError naming
// the file and the field; the CLI exits 2 with that line.
#include "learning/graph_file.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include "common/input_error.h"
#include "graphs.h"

namespace ml = marblebot::learning;

namespace {

nlohmann::json good() {
  return nlohmann::json::parse(R"({"start": 3, "p": {"1": 0.1, "2": 0.2, "3": 0.3},
      "edges": [[1, 2, 2.0], [2, 3, 1.5]], "reward_scale": 20, "dist_factor": 1.2,
      "dist_unit": 1.0, "gamma": 0.9})");
}

std::string errorOf(const nlohmann::json& j) {
  try {
    ml::parseRoomGraph(j, "g.json");
  } catch (const marblebot::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(GraphFile, ExamplesLoad) {
  const auto five = ml::readRoomGraph(ml::testing::example("fiveroom_seed.json"));
  EXPECT_EQ(five.labels.size(), 5u);
  EXPECT_EQ(five.start, 3);
  EXPECT_DOUBLE_EQ(five.params.dist_factor, 0.6);
  const auto fourteen = ml::readRoomGraph(ml::testing::example("fourteen_seed.json"));
  EXPECT_EQ(fourteen.labels.size(), 14u);
  EXPECT_EQ(fourteen.edges.size(), 15u);
  EXPECT_EQ(errorOf(good()), "");
  // The round trip.
  EXPECT_EQ(ml::parseRoomGraph(ml::roomGraphToJson(five), "x").edges.size(), 4u);
}

TEST(GraphFile, BadInputNamesTheFileAndField) {
  auto with = [](auto change) {
    nlohmann::json j = good();
    change(j);
    return errorOf(j);
  };
  EXPECT_EQ(with([](auto& j) {
              j["edges"].push_back({3, 4, 1.0});
            }),
            "g.json: edges[2]: unknown room 4 (no probability in p)");
  EXPECT_EQ(with([](auto& j) { j["edges"][1][2] = -1.5; }),
            "g.json: edges[1][2]: negative distance -1.500000");
  EXPECT_EQ(with([](auto& j) { j["p"]["2"] = -0.2; }),
            "g.json: p.2: negative probability -0.200000");
  EXPECT_EQ(with([](auto& j) { j["p"] = nlohmann::json::object(); }), "g.json: p: empty: no rooms");
  EXPECT_EQ(with([](auto& j) { j["p"]["4"] = 0.1; }),
            "g.json: edges: disconnected: room 4 cannot be reached from the start room 3");
  EXPECT_EQ(with([](auto& j) { j["p"]["x"] = 0.1; }), "g.json: p.x: not a room label");
  EXPECT_EQ(with([](auto& j) { j["p"]["4x"] = 0.1; }), "g.json: p.4x: not a room label")
      << "a label that only starts with a number";
  EXPECT_EQ(with([](auto& j) { j["p"]["1"] = "a"; }), "g.json: p.1: not a number");
  EXPECT_EQ(with([](auto& j) {
              j["p"] = {{"1", 0}, {"2", 0}, {"3", 0}};
            }),
            "g.json: p: every probability is 0");
  EXPECT_EQ(with([](auto& j) { j["start"] = 9; }), "g.json: start: room 9 has no probability in p");
  EXPECT_EQ(with([](auto& j) {
              j["edges"][0] = {1, 2};
            }),
            "g.json: edges[0]: not [a, b, distance]");
  EXPECT_EQ(with([](auto& j) {
              j["edges"].push_back({2, 1, 3.0});
            }),
            "g.json: edges[2]: repeats the edge 2-1");
  EXPECT_EQ(with([](auto& j) {
              j["edges"].push_back({2, 2, 3.0});
            }),
            "g.json: edges[2]: joins room 2 to itself");
  EXPECT_EQ(with([](auto& j) { j["gamma"] = 1.0; }), "g.json: gamma: not in [0, 1)");
  EXPECT_EQ(with([](auto& j) { j["dist_unit"] = 0; }), "g.json: dist_unit: not positive");
  EXPECT_EQ(with([](auto& j) { j["gama"] = 0.5; }), "g.json: gama: unknown key");
  EXPECT_EQ(with([](auto& j) { j.erase("edges"); }), "g.json: edges: missing");
}

TEST(GraphFile, NotJson) {
  const std::string path = ::testing::TempDir() + "/not_json.json";
  // Truncated; and a number beyond a double (the parser's out_of_range, not a parse_error).
  for (const char* text : {"{\"start\": 3, ", "{\"start\": 1E3333333311}"}) {
    std::ofstream(path, std::ios::trunc) << text;
    try {
      ml::readRoomGraph(path);
      FAIL() << "no error for " << text;
    } catch (const marblebot::InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path + ": not JSON", 0), 0u) << e.what();
    }
  }
}

// The executable: a bad graph is one line on stderr naming the file and field, exit 2.
TEST(SolveCommand, BadGraphExitsTwoWithOneLine) {
  const std::string path = ::testing::TempDir() + "/bad_graph.json";
  nlohmann::json j = good();
  j["edges"][0][2] = -2.0;
  std::ofstream(path) << j.dump();
  const std::string err = ::testing::TempDir() + "/bad_graph.err";
  const std::string cmd = std::string(MARBLEBOT_BIN_DIR) + "/marblebot-learner solve --graph " +
                          path + " --json > /dev/null 2> " + err;
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream in(err);
  std::string line, rest;
  std::getline(in, line);
  EXPECT_NE(line.find(path + ": edges[0][2]: negative distance"), std::string::npos) << line;
  EXPECT_FALSE(std::getline(in, rest)) << "more than one line: " << rest;
}

TEST(SolveCommand, PrintsOneJsonObject) {
  const std::string out = ::testing::TempDir() + "/solve.json";
  const std::string cmd = std::string(MARBLEBOT_BIN_DIR) + "/marblebot-learner solve --graph " +
                          ml::testing::example("fiveroom_seed.json") +
                          " --method q --episodes 10000 --json > " + out;
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream in(out);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["order"], nlohmann::json::parse("[3, 5, 4, 2, 1]"));
  EXPECT_EQ(j["moves"], nlohmann::json::parse("[5, 3, 4, 3, 2, 1]"));
  EXPECT_LT(j["gap"].get<double>(), 0.01);
  EXPECT_EQ(j["policy"], "q_learning");
}

// The text output: the episodes line is Q-learning's alone; DP's output has none.
TEST(SolveCommand, TheTextOutputCountsEpisodesOnlyForQLearning) {
  auto run = [](const std::string& method) {
    const std::string out = ::testing::TempDir() + "/solve_" + method + ".txt";
    const std::string cmd = std::string(MARBLEBOT_BIN_DIR) + "/marblebot-learner solve --graph " +
                            ml::testing::example("fiveroom_seed.json") + " --method " + method +
                            " --episodes 2000 > " + out;
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    std::ifstream in(out);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string q = run("q"), dp = run("dp");
  EXPECT_NE(q.find("\nepisodes 2000, updates "), std::string::npos) << q;
  EXPECT_EQ(dp.find("episodes"), std::string::npos) << dp;
  EXPECT_NE(dp.find("\norder  3 5 4 2 1"), std::string::npos) << dp;
}
