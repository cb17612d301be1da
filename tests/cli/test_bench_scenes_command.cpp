// varm bench-scenes: scene files for every family, readable by varm plan; bad families exit 2.

#include <gtest/gtest.h>

#include "support/run_cli.hpp"

namespace varm {
namespace {

TEST(BenchScenesCommand, WritesReadableScenes) {
  const std::string dir = test::temp_dir() + "/scenes";
  const test::CliRun r = test::run_varm({"bench-scenes", dir, "--per-family", "1", "--seed", "4"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"random-00", "wall-00", "passage-00", "channel-00"}) {
    const std::string path = dir + "/" + f + ".yaml";
    ASSERT_TRUE(test::file_exists(path)) << path;
    EXPECT_NE(test::run_varm({"plan", path, "--planner", "local"}).exit_code, 2) << path;
  }
  const test::CliRun again = test::run_varm({"bench-scenes", dir + "2", "--per-family", "1", "--seed", "4"});
  EXPECT_EQ(test::read_text(dir + "/wall-00.yaml"), test::read_text(dir + "2/wall-00.yaml"));
}

TEST(BenchScenesCommand, UnknownFamilyExitsTwo) {
  const test::CliRun r = test::run_varm({"bench-scenes", test::temp_dir(), "--families", "maze"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--families"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace varm
