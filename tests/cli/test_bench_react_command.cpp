// varm bench-react: one record per scene and method, each judged by the exact
// moving check (a success is a reached goal without contact), the table with
// a row per method; bad methods, periods and planar scenes exit 2 naming the
// option and write nothing.

#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"

namespace varm {
namespace {

// One small moving scene (the UR5, two obstacles), written by bench-scenes.
std::string moving_scene_dir() {
  static const std::string dir = [] {
    const std::string d = test::temp_dir() + "/moving";
    const test::CliRun r = test::run_varm(
        {"bench-scenes", d, "--moving", "--arm", "ur5", "--count", "1", "--obstacles", "2", "--seed", "2"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return d;
  }();
  return dir;
}

TEST(BenchReactCommand, EveryMethodGetsARecordJudgedByTheMovingCheck) {
  const std::string dir = moving_scene_dir();
  const std::string jsonl = test::temp_dir() + "/runs.jsonl";
  const test::CliRun r = test::run_varm({"bench-react", dir, "--jsonl", jsonl, "--plan-time-limit", "0.5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* method : {"| react |", "| react_no_damper |", "| replan |"})
    EXPECT_NE(r.out.find(method), std::string::npos) << r.out;
  std::istringstream lines(test::read_text(jsonl));
  std::string line;
  int records = 0;
  while (std::getline(lines, line)) {
    const nlohmann::json j = nlohmann::json::parse(line);
    ++records;
    EXPECT_EQ(j["scene"], "ur5-moving-00");
    EXPECT_EQ(j["family"], "ur5-moving");
    EXPECT_EQ(j["success"].get<bool>(), j["reached"].get<bool>() && !j["contact"].get<bool>()) << line;
    if (j["contact"].get<bool>()) {
      EXPECT_LE(j["min_clearance"].get<double>(), 0.0) << line;
    } else {
      EXPECT_GT(j["min_clearance"].get<double>(), 0.0) << line;
    }
    if (j["reached"].get<bool>()) {
      EXPECT_GE(j["time_to_goal"].get<double>(), 0.0) << line;
    }
    EXPECT_GE(j["steps"].get<int>(), 1) << line;
  }
  EXPECT_EQ(records, 3);
}

TEST(BenchReactCommand, BadOptionsExitTwoAndWriteNothing) {
  const std::string dir = moving_scene_dir();
  const std::string table = test::temp_dir() + "/table.md";
  const test::CliRun method = test::run_varm({"bench-react", dir, "--methods", "react,neo", "--table", table});
  EXPECT_EQ(method.exit_code, 2);
  EXPECT_NE(method.err.find("--methods"), std::string::npos) << method.err;
  const test::CliRun period = test::run_varm({"bench-react", dir, "--replan-period", "0", "--table", table});
  EXPECT_EQ(period.exit_code, 2);
  EXPECT_NE(period.err.find("--replan-period"), std::string::npos) << period.err;
  const test::CliRun planar = test::run_varm(
      {"bench-react", std::string(VARM_SOURCE_DIR) + "/scenarios/fig6a.yaml", "--table", table});
  EXPECT_EQ(planar.exit_code, 2);
  EXPECT_NE(planar.err.find("SCENES"), std::string::npos) << planar.err;
  const test::CliRun missing = test::run_varm({"bench-react", dir + "/none.yaml", "--table", table});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_FALSE(test::file_exists(table));
}

}  // namespace
}  // namespace varm
