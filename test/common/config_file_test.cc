// common/config_file.h: the one config reader and its one rule, an unknown key is an
// error naming the file and the key; and the readers that use it (sim, control,
// perception configs; worlds; layouts) follow that rule.
#include "common/config_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/input_error.h"
#include "common/world.h"

namespace marblebot {
namespace {
namespace fs = std::filesystem;

std::string writeTemp(const std::string& name, const std::string& text) {
  const fs::path path = fs::temp_directory_path() / (std::to_string(::getpid()) + "_" + name);
  std::ofstream(path) << text;
  return path.string();
}

TEST(ConfigMap, ReadsKnownKeysAndRejectsTheRestNamingFileAndKey) {
  const std::string path =
      writeTemp("cfg.yaml", "a: 1.5\nn: 3\nflag: true\nname: x\nsec: {b: 2, typo: 1}\n");
  ConfigMap root = ConfigMap::load(path);
  double a = 0;
  int n = 0;
  bool flag = false;
  std::string name;
  root.read("a", &a);
  root.read("n", &n);
  root.read("flag", &flag);
  root.read("name", &name);
  double missing = 7;
  root.read("missing", &missing);
  EXPECT_EQ(a, 1.5);
  EXPECT_EQ(n, 3);
  EXPECT_TRUE(flag);
  EXPECT_EQ(name, "x");
  EXPECT_EQ(missing, 7) << "absent keys leave the default";
  ConfigMap sec = root.section("sec");
  EXPECT_EQ(sec.number("b"), 2.0);
  try {
    sec.finish();
    FAIL() << "sec.typo is unknown";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), path);
    EXPECT_EQ(e.field(), "sec.typo");
    EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos);
  }
  EXPECT_NO_THROW(root.finish());
  fs::remove(path);
}

TEST(ConfigMap, WrongTypesEmptyFilesAndAllowedKeys) {
  const std::string path = writeTemp("cfg2.yaml", "n: 2.5\nflag: maybe\nsec: [1]\nnote: hi\n");
  ConfigMap root = ConfigMap::load(path);
  int n = 0;
  bool flag = false;
  EXPECT_THROW(root.read("n", &n), InputError);
  EXPECT_THROW(root.read("flag", &flag), InputError);
  EXPECT_THROW(root.section("sec"), InputError);
  root.allow({"note"});
  EXPECT_NO_THROW(root.finish());
  const std::string empty = writeTemp("empty.yaml", "");
  EXPECT_NO_THROW(ConfigMap::load(empty).finish());
  EXPECT_THROW(ConfigMap::load(empty + ".absent"), InputError);
  fs::remove(path);
  fs::remove(empty);
}

// The world loader follows the same rule (it had none at the top level).
TEST(ConfigMap, AWorldWithATypoIsRefused) {
  const fs::path dir = fs::path(MARBLEBOT_SOURCE_DIR) / "test/integration/sim_worlds";
  std::ifstream in(dir / "corridor.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const fs::path tmp = fs::temp_directory_path() / ("typo_world_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  fs::copy_file(dir / "corridor.png", tmp / "corridor.png", fs::copy_options::overwrite_existing);
  const fs::path copy = tmp / "corridor.yaml";
  std::ofstream(copy) << text << "wall_heigth: 2.0\n";
  try {
    loadWorld(copy.string());
    FAIL() << "wall_heigth is a typo";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "wall_heigth");
  }
  fs::remove_all(tmp);
}

}  // namespace
}  // namespace marblebot
