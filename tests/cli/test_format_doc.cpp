// docs/FORMAT.md: every example works as printed, and every key the loaders
// accept is documented.
//
// An example is a ```yaml block right after "<!-- example: COMMAND -->"; it is
// run through the CLI. A fragment ("<!-- fragment: arm|points|obstacles -->")
// goes through its loader.

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"
#include "varm/error.hpp"
#include "varm/fields.hpp"
#include "varm/io/run/ik_request.hpp"
#include "varm/io/read/model_io.hpp"
#include "varm/io/read/obstacles_io.hpp"
#include "varm/io/read/planner_io.hpp"
#include "varm/planning/reactive_controller.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/io/read/shapes_io.hpp"
#include "varm/io/read/simulation_io.hpp"
#include "varm/io/run/solve_request.hpp"

namespace varm {
namespace {

using test::run_varm;

const std::string& format_doc() {
  static const std::string text = test::read_text(std::string(VARM_SOURCE_DIR) + "/docs/FORMAT.md");
  return text;
}

// (kind, name, yaml) for every marked block.
struct DocBlock {
  std::string kind, name, yaml;
};
std::vector<DocBlock> doc_blocks() {
  std::vector<DocBlock> out;
  static const std::regex re("<!-- (example|fragment): ([a-z-]+) -->\\n```yaml\\n([\\s\\S]*?)```");
  const std::string& d = format_doc();
  for (auto it = std::sregex_iterator(d.begin(), d.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back({(*it)[1], (*it)[2], (*it)[3]});
  return out;
}

std::string doc_example(const std::string& command) {
  for (const DocBlock& b : doc_blocks())
    if (b.kind == "example" && b.name == command) return b.yaml;
  ADD_FAILURE() << "docs/FORMAT.md has no example for " << command;
  return "";
}

TEST(FormatDoc, HasOneExamplePerCommand) {
  std::map<std::string, int> seen;
  for (const DocBlock& b : doc_blocks())
    if (b.kind == "example") ++seen[b.name];
  for (const char* c : {"solve", "solve-urdf", "ik", "plan", "simulate", "bench-scenes", "bench-plan", "srdf"})
    EXPECT_EQ(seen[c], 1) << c;
  EXPECT_EQ(seen.size(), 8u);
  // The repository never points users at files they do not have.
  EXPECT_EQ(format_doc().find("shared/"), std::string::npos);
}

TEST(FormatDoc, SolveExampleRuns) {
  const test::CliRun r = run_varm({"solve", test::temp_file(doc_example("solve"))});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["rank"], 4);
  EXPECT_EQ(j["case"], "singular");
  // And from standard input.
  EXPECT_EQ(run_varm({"solve", "-"}, doc_example("solve")).exit_code, 0);
}

// The spatial example, in a folder where robots/ is the repository's.
TEST(FormatDoc, SolveUrdfExampleRuns) {
  const std::string dir = test::temp_dir();
  std::filesystem::create_directory_symlink(std::string(VARM_SOURCE_DIR) + "/robots", dir + "/robots");
  std::ofstream(dir + "/request.yaml") << doc_example("solve-urdf");
  const test::CliRun r = run_varm({"solve", dir + "/request.yaml"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["rows"], 6);
  EXPECT_EQ(j["cols"], 7);
  EXPECT_EQ(j["tau"].size(), 7u);
  EXPECT_NEAR(j["tau"][0].get<double>(), 0.0, 1e-12);  // a vertical load: no torque about the vertical joint 1
}

TEST(FormatDoc, IkExampleIsSolved) {
  const std::string dir = test::temp_dir();
  std::filesystem::create_directory_symlink(std::string(VARM_SOURCE_DIR) + "/robots", dir + "/robots");
  std::ofstream(dir + "/request.yaml") << doc_example("ik");
  const test::CliRun r = run_varm({"ik", dir + "/request.yaml"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["status"], "solved");
}

TEST(FormatDoc, PlanExampleReachesItsGoal) {
  const std::string dir = test::temp_dir();
  const test::CliRun r = run_varm({"plan", test::temp_file(doc_example("plan")), "--planner", "local", "--json",
                                   dir + "/p.json", "--svg", dir + "/p.svg", "--html", dir + "/p.html",
                                   "--trajectory", dir + "/p.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(test::read_text(dir + "/p.json"));
  EXPECT_EQ(j["status"], "reached");
  EXPECT_EQ(j["trajectory"]["status"], "ok");
  EXPECT_EQ(j["trajectory"]["rate"], 500.0);
}

TEST(FormatDoc, SimulateExampleReachesItsGoal) {
  const std::string dir = test::temp_dir();
  const test::CliRun r = run_varm({"simulate", test::temp_file(doc_example("simulate")), "--json", dir + "/s.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_EQ(nlohmann::json::parse(test::read_text(dir + "/s.json"))["reached"], true);
}

// The example has the keys of a scene that bench-scenes writes, and plans.
TEST(FormatDoc, BenchScenesExampleIsAWrittenScene) {
  const std::string dir = test::temp_dir();
  const test::CliRun r = run_varm({"bench-scenes", dir, "--per-family", "1", "--families", "wall"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::Scenario written = io::load_scenario(dir + "/wall-00.yaml");
  const std::string path = test::temp_file(doc_example("bench-scenes"));
  const io::Scenario shown = io::load_scenario(path);
  std::set<std::string> a, b;
  for (const auto& kv : io::load_document(dir + "/wall-00.yaml").node) a.insert(kv.first.Scalar());
  for (const auto& kv : io::load_document(path).node) b.insert(kv.first.Scalar());
  EXPECT_EQ(a, b);
  EXPECT_EQ(shown.name, written.name);
  const test::CliRun p = run_varm({"plan", path, "--planner", "local"});
  EXPECT_EQ(p.exit_code, 0) << p.err;
}

TEST(FormatDoc, BenchPlanExampleIsABenchmark) {
  const std::string dir = test::temp_dir();
  std::ofstream(dir + "/corner-01.yaml") << doc_example("bench-plan");
  const test::CliRun r = run_varm({"bench-plan", dir, "--planners", "local,hybrid", "--time-limit", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("| local | corner | 1 | 100 |"), std::string::npos) << r.out;
}

TEST(FormatDoc, SrdfExampleWritesAnSrdf) {
  const std::string dir = test::temp_dir();
  std::filesystem::create_directory_symlink(std::string(VARM_SOURCE_DIR) + "/robots", dir + "/robots");
  std::ofstream(dir + "/arm.yaml") << doc_example("srdf");
  const test::CliRun r = run_varm({"srdf", dir + "/arm.yaml", "--samples", "500", "-o", dir + "/ur5.srdf"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(test::read_text(dir + "/ur5.srdf").find("reason=\"Adjacent\""), std::string::npos);
}

TEST(FormatDoc, FragmentsLoad) {
  int count = 0;
  for (const DocBlock& b : doc_blocks()) {
    if (b.kind != "fragment") continue;
    ++count;
    const io::Field root = io::parse_document(b.yaml, "FORMAT.md fragment");
    if (b.name == "arm") {
      EXPECT_NO_THROW(io::read_arm(root.optional("arm"))) << b.yaml;
    } else if (b.name == "points") {
      EXPECT_FALSE(io::read_points(root.optional("points")).empty()) << b.yaml;
    } else if (b.name == "obstacles") {
      EXPECT_EQ(io::read_obstacles(root.optional("obstacles")).size(), 4) << b.yaml;
    } else if (b.name == "moving-obstacles") {
      ObstacleMotions motions;
      EXPECT_EQ(io::read_obstacles_and_motions(root.optional("obstacles"), motions).size(), 4) << b.yaml;
      EXPECT_TRUE(motions[0].moves() && motions[1].moves() && !motions[2].moves()) << b.yaml;
    } else {
      ADD_FAILURE() << "unknown fragment " << b.name;
    }
  }
  EXPECT_GE(count, 4);
}

// The keys a loader accepts, from its own message for an unknown key.
std::vector<std::string> keys_allowed_by(const std::function<void()>& load) {
  try {
    load();
  } catch (const InputError& e) {
    const std::string m = e.what();
    const size_t a = m.find("one of the keys ");
    const size_t b = m.find(", found", a);
    if (a == std::string::npos || b == std::string::npos) {
      ADD_FAILURE() << m;
      return {};
    }
    std::vector<std::string> keys;
    std::stringstream in(m.substr(a + 16, b - a - 16));
    std::string k;
    while (std::getline(in, k, ',')) keys.push_back(k.substr(k.find_first_not_of(' ')));
    return keys;
  }
  ADD_FAILURE() << "no error for an unknown key";
  return {};
}

TEST(FormatDoc, EveryKeyTheLoadersAcceptIsDocumented) {
  const std::string arm = "arm: {planar: {links: {count: 2, length: 0.4, mass: 1}}}\n";
  const std::string scene = arm + "start: [0.1, 0.2]\ngoal: [0.5, 0.2]\n";
  auto scenario = [](const std::string& text) { return io::read_scenario(io::parse_document(text, "t"), "t"); };
  auto request = [](const std::string& text) { return io::read_solve_request(io::parse_document(text, "t")); };
  const std::vector<std::pair<const char*, std::function<void()>>> loaders = {
      {"scenario", [&] { scenario(scene + "zzzzzz: 1\n"); }},
      {"request", [&] { request(arm + "q: [0, 0]\ndx: [0, 0]\nzzzzzz: 1\n"); }},
      {"ik request", [&] { io::read_ik_request(io::parse_document(arm + "target: [0.5, 0]\nzzzzzz: 1\n", "t")); }},
      {"ik target", [&] {
         io::read_ik_request(io::parse_document(arm + "target: {position: [0.5, 0], zzzzzz: 1}\n", "t"));
       }},
      {"ik spatial target", [&] {
         io::read_ik_request(io::parse_document("arm: {urdf: " + std::string(VARM_SOURCE_DIR) +
                                                    "/robots/ur5.urdf}\ntarget: {position: [0.5, 0, 0.2], zzzzzz: 1}\n",
                                                "t"));
       }},
      {"arm", [&] { scenario("arm: {planar: {links: {count: 2, length: 0.4}}, zzzzzz: 1}\nstart: [0, 0]\ngoal: [0.5, 0]\n"); }},
      {"arm urdf", [&] {
         scenario("arm: {urdf: " + std::string(VARM_SOURCE_DIR) +
                  "/robots/ur5.urdf, zzzzzz: 1}\nstart: [0, 0, 0, 0, 0, 0]\ngoal: [0.5, 0, 0.2]\n");
       }},
      {"arm.planar", [&] { scenario("arm: {planar: {links: {count: 2, length: 0.4}, zzzzzz: 1}}\nstart: [0, 0]\ngoal: [0.5, 0]\n"); }},
      {"link", [&] { scenario("arm: {planar: {links: [{length: 0.4, zzzzzz: 1}]}}\nstart: [0]\ngoal: [0.3, 0]\n"); }},
      {"point on a link", [&] { scenario(scene + "points: [{link: 1, zzzzzz: 1}]\n"); }},
      {"obstacle", [&] { io::read_obstacles(io::parse_document("obstacles: [{zzzzzz: 1}]", "t").optional("obstacles")); }},
      {"circle", [&] {
         io::read_obstacles(io::parse_document("obstacles: [{circle: {zzzzzz: 1}}]", "t").optional("obstacles"));
       }},
      {"moveit", [&] { scenario("arm: {urdf: " + std::string(VARM_SOURCE_DIR) + "/robots/ur5.urdf}\nmoveit: {zzzzzz: 1}\n"); }},
      {"arm.attached", [&] {
         scenario("arm: {urdf: " + std::string(VARM_SOURCE_DIR) +
                  "/robots/ur5.urdf, attached: [{zzzzzz: 1}]}\nstart: [0, 0, 0, 0, 0, 0]\ngoal: [0.5, 0, 0.2]\n");
       }},
      {"3d obstacle", [&] { io::read_shapes(io::parse_document("obstacles: [{zzzzzz: 1}]", "t").optional("obstacles")); }},
      {"moving 3d obstacle", [&] {
         ObstacleMotions motions;
         io::read_shapes_and_motions(io::parse_document("obstacles: [{sphere: {zzzzzz: 1}}]", "t").optional("obstacles"), "",
                                     motions);
       }},
      {"moving obstacle", [&] {
         ObstacleMotions motions;
         io::read_obstacles_and_motions(io::parse_document("obstacles: [{circle: {zzzzzz: 1}}]", "t").optional("obstacles"),
                                       motions);
       }},
      {"moving polygon", [&] {
         ObstacleMotions motions;
         io::read_obstacles_and_motions(
             io::parse_document("obstacles: [{polygon: [[0, 0], [1, 0], [0, 1]], zzzzzz: 1}]", "t").optional("obstacles"),
             motions);
       }},
      {"cone", [&] { io::read_shapes(io::parse_document("obstacles: [{cone: {zzzzzz: 1}}]", "t").optional("obstacles")); }},
      {"mesh", [&] { io::read_shapes(io::parse_document("obstacles: [{mesh: {zzzzzz: 1}}]", "t").optional("obstacles")); }},
      {"planner", [&] { scenario(scene + "planner: {zzzzzz: 1}\n"); }},
      {"controller", [&] { scenario(scene + "controller: {zzzzzz: 1}\n"); }},
      {"solver", [&] { request(arm + "q: [0, 0]\ndx: [0, 0]\nsolver: {zzzzzz: 1}\n"); }},
      {"simulation", [&] { io::read_simulation(scenario(scene + "simulation: {zzzzzz: 1}\n")); }},
      {"gains", [&] { io::read_simulation(scenario(scene + "simulation: {gains: {zzzzzz: 1}}\n")); }},
      {"rule point", [&] { io::read_simulation(scenario(scene + "simulation: {end_point: {rule: point, zzzzzz: 1}}\n")); }},
      {"rule joint", [&] { io::read_simulation(scenario(scene + "simulation: {end_point: {rule: joint, zzzzzz: 1}}\n")); }},
      {"limits", [&] { scenario(scene + "limits: {zzzzzz: 1}\n"); }},
      {"trajectory", [&] { scenario(scene + "trajectory: {zzzzzz: 1}\n"); }},
      {"joint_limits.yaml", [&] {
         const std::string dir = test::temp_dir();
         std::ofstream(dir + "/jl.yaml") << "zzzzzz: 1\n";
         scenario(scene + "limits: {file: " + dir + "/jl.yaml}\n");
       }},
      {"joint_limits.yaml joint", [&] {
         const std::string dir = test::temp_dir();
         std::ofstream(dir + "/jl.yaml") << "joint_limits: {joint1: {zzzzzz: 1}}\n";
         scenario(scene + "limits: {file: " + dir + "/jl.yaml}\n");
       }},
  };
  for (const auto& [what, load] : loaders) {
    const std::vector<std::string> keys = keys_allowed_by(load);
    EXPECT_FALSE(keys.empty()) << what;
    for (const std::string& k : keys) EXPECT_NE(format_doc().find("`" + k + "`"), std::string::npos) << what << ": " << k;
  }
}

// Every field of the options structs (their visit_fields lists) has a row in
// its section's table: "| `key` |" between the section's heading and the next.
TEST(FormatDoc, EveryOptionFieldHasARowInItsTable) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> tables = {
      {"## `planner:`", field_names<PlannerOptions>()},
      {"## `solver:`", field_names<SolverOptions>()},
      {"## `simulation:`", field_names<SimulationOptions>()},
      {"## `controller:`", field_names<ReactiveOptions>()},
      {"## `hybrid:`", field_names<HybridSettings>()},
  };
  const std::string& d = format_doc();
  for (const auto& [heading, keys] : tables) {
    const size_t begin = d.find(heading + "\n");
    ASSERT_NE(begin, std::string::npos) << heading;
    const std::string section = d.substr(begin, d.find("\n## ", begin + 1) - begin);
    EXPECT_FALSE(keys.empty()) << heading;
    for (const std::string& k : keys)
      EXPECT_NE(section.find("\n| `" + k + "` |"), std::string::npos) << heading << ": " << k;
  }
}

}  // namespace
}  // namespace varm
