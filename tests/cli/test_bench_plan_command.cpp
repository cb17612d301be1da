// varm bench-plan: a record per scene and planner, no success that the final
// check rejects, the table, the JSON lines and the plot written whole.

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <filesystem>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"
#include "support/sanitize.hpp"

namespace varm {
namespace {

TEST(BenchPlanCommand, RunsEveryScenarioWithEveryPlanner) {
  const std::string dir = test::temp_dir();
  const std::string scenes = dir + "/scenes";
  ASSERT_EQ(test::run_varm({"bench-scenes", scenes, "--per-family", "1", "--seed", "2"}).exit_code, 0);
  // The default planners: local, null_space, varm_rrt_connect, rrt_connect, rrt_connect_raw, hybrid.
  const test::CliRun r =
      test::run_varm({"bench-plan", scenes, "--time-limit", "0.2", "--jsonl", dir + "/runs.jsonl", "--svg", dir + "/plot.svg", "--table",
                      dir + "/table.md"});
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
    // Issue 17 item 4: the end-point lower bound of the scene and, for a
    // success, the path's end-point length over it; the time without the
    // goal configurations.
    ASSERT_TRUE(j["bound_m"].is_number()) << line;
    EXPECT_GT(j["bound_m"].get<double>(), 0.0) << line;
    EXPECT_NEAR(j["time_without_goals_ms"].get<double>(), j["time_ms"].get<double>() - j["goal_ms"].get<double>(),
                1e-9 * j["time_ms"].get<double>());
    EXPECT_GE(j["time_without_goals_ms"].get<double>(), 0.0);
    if (j["success"] == true) {
      const double end = j["end_length"].get<double>(), bound = j["bound_m"].get<double>();
      EXPECT_NEAR(j["bound_ratio"].get<double>(), end / bound, 1e-9 * end / bound) << line;
    } else {
      EXPECT_TRUE(j["bound_ratio"].is_null()) << line;
    }
  }
  EXPECT_EQ(count, 4 * 6);
  EXPECT_EQ(test::read_text(dir + "/table.md"), r.out);
  for (const char* p : {"| local | all |", "| hybrid | channel |", "| rrt_connect | wall |", "| rrt_connect_raw | all |",
                        "| varm_rrt_connect | passage |",
                        "| median end-point / bound |", "| median time without goal configurations ms |"})
    EXPECT_NE(r.out.find(p), std::string::npos) << p;
  EXPECT_NE(test::read_text(dir + "/plot.svg").find("</svg>"), std::string::npos);
}

// issue 18 item 6: run k of `bench-plan --runs N --seed S` is a standalone
// `plan --seed S+k`: OMPL is seeded per run, not once per process.
TEST(BenchPlanCommand, RunKEqualsAStandaloneRunWithItsSeed) {
  const std::string dir = test::temp_dir();
  const std::string scene = std::string(VARM_SOURCE_DIR) + "/scenarios/deadlock_escape.yaml";
  std::filesystem::create_directory(dir + "/scenes");
  std::filesystem::copy_file(scene, dir + "/scenes/deadlock_escape.yaml");
  // Two runs under ASan + UBSan (each is a bench run and a standalone one), three in Release.
  const int n = test::sized(3, 2);
  const test::CliRun bench = test::run_varm({"bench-plan", dir + "/scenes", "--planners", "varm_rrt_connect,hybrid", "--runs",
                                             std::to_string(n), "--seed", "1", "--time-limit", "60", "--jsonl",
                                             dir + "/runs.jsonl"});
  ASSERT_EQ(bench.exit_code, 0) << bench.err;
  std::istringstream lines(test::read_text(dir + "/runs.jsonl"));
  std::vector<nlohmann::json> runs;  // for each run: varm_rrt_connect, hybrid
  for (std::string line; std::getline(lines, line);) runs.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(runs.size(), static_cast<size_t>(2 * n));
  const std::pair<const char*, const char*> planners[] = {{"varm_rrt_connect", "global"}, {"hybrid", "hybrid"}};
  for (int run = 0; run < n; ++run)
    for (int p = 0; p < 2; ++p) {
      const nlohmann::json& rec = runs[static_cast<size_t>(2 * run + p)];
      ASSERT_EQ(rec["planner"], planners[p].first);
      ASSERT_EQ(rec["success"], true) << rec.dump();
      const std::string json = dir + "/plan.json";
      const test::CliRun one = test::run_varm({"plan", scene, "--planner", planners[p].second, "--seed",
                                               std::to_string(1 + run), "--time-limit", "60", "--json", json});
      ASSERT_EQ(one.exit_code, 0) << one.err;
      const nlohmann::json j = nlohmann::json::parse(test::read_text(json));
      // The joint path length, summed as path_metrics sums it.
      double length = 0.0;
      for (size_t w = 1; w < j["path"].size(); ++w) {
        double sq = 0.0;
        for (size_t k = 0; k < j["path"][w].size(); ++k) {
          const double d = j["path"][w][k].get<double>() - j["path"][w - 1][k].get<double>();
          sq += d * d;
        }
        length += std::sqrt(sq);
      }
      EXPECT_NEAR(rec["joint_length"].get<double>(), length, 1e-9 * length) << planners[p].first << " run " << run;
    }
  // The seeds differ, so the paths do (a check that the comparison can fail).
  EXPECT_NE(runs[1]["joint_length"], runs[3]["joint_length"]);
}

TEST(BenchPlanCommand, BadInputExitsTwoAndWritesNothing) {
  const std::string dir = test::temp_dir();
  EXPECT_EQ(test::run_varm({"bench-plan", dir + "/missing"}).exit_code, 2);
  EXPECT_EQ(test::run_varm({"bench-plan", dir}).exit_code, 2);  // no scenario files
  const test::CliRun r = test::run_varm({"bench-plan", dir, "--planners", "astar", "--jsonl", dir + "/r.jsonl"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(test::file_exists(dir + "/r.jsonl"));
}

TEST(BenchPlanCommand, TakesSceneFilesAsWellAsFolders) {
  const std::string dir = test::temp_dir();
  const std::string scenes = dir + "/scenes";
  ASSERT_EQ(test::run_varm({"bench-scenes", scenes, "--per-family", "1", "--seed", "3"}).exit_code, 0);
  const test::CliRun r = test::run_varm({"bench-plan", scenes + "/wall-00.yaml", scenes + "/random-00.yaml",
                                         "--planners", "local", "--jsonl", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // --jsonl - takes standard output: two records, and the table is not printed there.
  std::istringstream lines(r.out);
  std::string line;
  std::vector<std::string> scenes_run;
  while (std::getline(lines, line)) scenes_run.push_back(nlohmann::json::parse(line)["scene"]);
  EXPECT_EQ(scenes_run.size(), 2u);
  EXPECT_NE(r.err.find("2 runs over 2 scenes"), std::string::npos) << r.err;
  // An output over a scene file is a usage error and leaves the scene as it was.
  const std::string before = test::read_text(scenes + "/wall-00.yaml");
  EXPECT_EQ(test::run_varm({"bench-plan", scenes, "--planners", "local", "--table", scenes + "/wall-00.yaml"})
                .exit_code,
            2);
  EXPECT_EQ(test::read_text(scenes + "/wall-00.yaml"), before);
}

// Issue 27: `--arm ARM.yaml DIR` over a MotionBenchMaker-layout folder of
// MoveIt problems (scenarios/moveit/box: scene0001.yaml + request0001.yaml, ...).
TEST(BenchPlanCommand, MoveitProblemsWithTheArmGiveARecordPerProblemAndPlanner) {
  const std::string root = VARM_SOURCE_DIR;
  // The committed family (10 problems), or its first 3 under ASan (a copy in a
  // folder of the same name: the family is the folder's name).
  std::string box = root + "/scenarios/moveit/box";
  const int problems = test::sized(10, 3);
  if (test::kSanitized) {
    const std::string copy = test::temp_dir() + "/box";
    std::filesystem::create_directories(copy);
    for (int k = 1; k <= problems; ++k)
      for (const char* kind : {"scene", "request"}) {
        char file[32];
        std::snprintf(file, sizeof file, "/%s%04d.yaml", kind, k);
        std::filesystem::copy_file(box + file, copy + file);
      }
    box = copy;
  }
  int found = 0;
  for (const auto& f : std::filesystem::directory_iterator(box))
    if (f.path().filename().string().rfind("scene", 0) == 0) ++found;
  ASSERT_EQ(found, problems);
  const test::CliRun r = test::run_varm({"bench-plan", "--arm", root + "/robots/panda_moveit.yaml", box, "--planners",
                                         "hybrid,rrt_connect", "--time-limit", "2", "--jsonl", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(r.out);
  std::map<std::string, std::vector<std::string>> planners_of;  // scene -> planners, in order
  for (std::string line; std::getline(lines, line);) {
    const nlohmann::json j = nlohmann::json::parse(line);
    EXPECT_EQ(j["family"], "box") << line;
    planners_of[j["scene"].get<std::string>()].push_back(j["planner"]);
    EXPECT_FALSE(j["success"] == true && j["check_passed"] != true) << line;
    EXPECT_EQ(j["links"], 7) << line;
  }
  ASSERT_EQ(planners_of.size(), static_cast<size_t>(problems));
  int n = 0;
  for (const auto& [scene, planners] : planners_of) {
    char expected[16];
    std::snprintf(expected, sizeof expected, "box-%04d", ++n);
    EXPECT_EQ(scene, expected);
    EXPECT_EQ(planners, (std::vector<std::string>{"hybrid", "rrt_connect"})) << scene;
  }
  EXPECT_NE(r.err.find(std::to_string(2 * problems) + " runs over " + std::to_string(problems) + " scenes"),
            std::string::npos)
      << r.err;
}

TEST(BenchPlanCommand, MoveitFoldersWithoutProblemsOrRequestsExitTwo) {
  const std::string root = VARM_SOURCE_DIR;
  const std::string arm = root + "/robots/panda_moveit.yaml";
  const std::string dir = test::temp_dir();
  // A family folder with no sceneNNNN.yaml.
  std::filesystem::create_directories(dir + "/empty/box");
  test::CliRun r = test::run_varm({"bench-plan", "--arm", arm, dir + "/empty", "--jsonl", dir + "/r.jsonl"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("varm: error: SCENES: expected MoveIt problems", 0), 0u) << r.err;
  EXPECT_EQ(r.out, "");
  // A scene without its request.
  std::filesystem::create_directories(dir + "/lone/box");
  std::filesystem::copy_file(root + "/scenarios/moveit/box/scene0001.yaml", dir + "/lone/box/scene0001.yaml");
  r = test::run_varm({"bench-plan", "--arm", arm, dir + "/lone", "--jsonl", dir + "/r.jsonl"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("varm: error: SCENES: expected a request0001.yaml beside", 0), 0u) << r.err;
  // A scenario file in place of the folder.
  r = test::run_varm({"bench-plan", "--arm", arm, root + "/scenarios/panda_reach.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("SCENES"), std::string::npos) << r.err;
  // A bad scene: exit 2 naming its field, nothing written.
  std::filesystem::create_directories(dir + "/bad/box");
  std::string scene = test::read_text(root + "/scenarios/moveit/box/scene0001.yaml");
  scene.replace(scene.find("type: 1,"), 8, "type: 9,");
  std::ofstream(dir + "/bad/box/scene0001.yaml") << scene;
  std::filesystem::copy_file(root + "/scenarios/moveit/box/request0001.yaml", dir + "/bad/box/request0001.yaml");
  r = test::run_varm({"bench-plan", "--arm", arm, dir + "/bad", "--jsonl", dir + "/r.jsonl"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("moveit.scene: world.collision_objects[1].primitives[1].type"), std::string::npos) << r.err;
  EXPECT_FALSE(test::file_exists(dir + "/r.jsonl"));
}

}  // namespace
}  // namespace varm
