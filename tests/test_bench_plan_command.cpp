// varm bench-plan: a record per scene and planner, no success that the final
// check rejects, the table, the JSON lines and the plot written whole.

#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"

namespace varm {
namespace {

TEST(BenchPlanCommand, RunsEveryScenarioWithEveryPlanner) {
  const std::string dir = test::temp_dir();
  const std::string scenes = dir + "/scenes";
  ASSERT_EQ(test::run_varm({"bench-scenes", scenes, "--per-family", "1", "--seed", "2"}).exit_code, 0);
  const test::CliRun r = test::run_varm({"bench-plan", scenes, "--planners", "local,null_space,hybrid,rrt_connect",
                                         "--time-limit", "0.2", "--jsonl", dir + "/runs.jsonl", "--svg",
                                         dir + "/plot.svg", "--table", dir + "/table.md"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(test::read_text(dir + "/runs.jsonl"));
  std::string line;
  int count = 0;
  while (std::getline(lines, line)) {
    const nlohmann::json j = nlohmann::json::parse(line);
    ++count;
    if (j["success"] == true) {
      EXPECT_EQ(j["check_passed"], true) << line;
    }
    for (const char* key : {"scene", "family", "planner", "status", "time_ms"}) EXPECT_TRUE(j.contains(key));
  }
  EXPECT_EQ(count, 4 * 4);
  EXPECT_EQ(test::read_text(dir + "/table.md"), r.out);
  for (const char* p : {"| local | all |", "| hybrid | channel |", "| rrt_connect | wall |"})
    EXPECT_NE(r.out.find(p), std::string::npos) << p;
  EXPECT_NE(test::read_text(dir + "/plot.svg").find("</svg>"), std::string::npos);
}

TEST(BenchPlanCommand, BadInputExitsTwoAndWritesNothing) {
  const std::string dir = test::temp_dir();
  EXPECT_EQ(test::run_varm({"bench-plan", dir + "/missing"}).exit_code, 2);
  EXPECT_EQ(test::run_varm({"bench-plan", dir}).exit_code, 2);  // no scenario files
  const test::CliRun r = test::run_varm({"bench-plan", dir, "--planners", "astar", "--jsonl", dir + "/r.jsonl"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(test::file_exists(dir + "/r.jsonl"));
}

}  // namespace
}  // namespace varm
