// `varm plan`: exit codes, outputs written whole or not at all, one-line summary.

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "varm/planning/planner_registry.hpp"

#include "support/run_cli.hpp"
#include "varm/error.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/planning/hybrid_planner.hpp"
#include "varm/planning/planar.hpp"

namespace varm {
namespace {

using test::file_exists;
using test::run_varm;

std::string scenario(const std::string& name) {
  return std::string(VARM_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

TEST(PlanCommand, ReachedExitsZeroAndWritesEveryOutput) {
  const std::string dir = test::temp_dir();
  const test::CliRun r = run_varm({"plan", scenario("fig6a"), "--json", dir + "/p.json", "--csv",
                                   dir + "/p.csv", "--svg", dir + "/p.svg", "--html", dir + "/p.html",
                                   "--areas"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("reached"), std::string::npos);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
  const nlohmann::json j = nlohmann::json::parse(test::read_text(dir + "/p.json"));
  EXPECT_EQ(j["reached"], true);
  EXPECT_GT(j["min_clearance"].get<double>(), 0.0);
  for (const char* f : {"/p.csv", "/p.svg", "/p.html"}) EXPECT_TRUE(file_exists(dir + f)) << f;
}

TEST(PlanCommand, WithoutJsonFileTheResultGoesToStdout) {
  const test::CliRun r = run_varm({"plan", scenario("fig6b")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["status"], "reached");
}

TEST(PlanCommand, DeadlockExitsOneAndSaysSo) {
  // The hybrid (the default planner): its local phase stalls, and no goal configuration is found.
  const test::CliRun r = run_varm({"plan", scenario("deadlock")});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("stalled"), std::string::npos) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "stalled");
  EXPECT_EQ(j["reached"], false);
  // The paper's planner: its deadlock rule.
  const test::CliRun l = run_varm({"plan", scenario("deadlock"), "--planner", "local"});
  EXPECT_EQ(l.exit_code, 1);
  EXPECT_NE(l.err.find("deadlock"), std::string::npos) << l.err;
  EXPECT_EQ(nlohmann::json::parse(l.out)["status"], "deadlock");
}

TEST(PlanCommand, BadInputExitsTwoAndLeavesNoFile) {
  const std::string dir = test::temp_dir();
  const std::string bad = test::temp_file(test::read_text(scenario("fig6a")) +
                                          "  k_i: 0.5\n");  // appended to `planner:`
  const test::CliRun r = run_varm({"plan", bad, "--json", dir + "/p.json", "--svg", dir + "/p.svg"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("planner.k_i"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(dir + "/p.json"));
  EXPECT_FALSE(file_exists(dir + "/p.svg"));
  // An output that cannot be written: exit 2, and the other outputs are removed too.
  const test::CliRun w = run_varm({"plan", scenario("fig6a"), "--svg", dir + "/p.svg", "--json",
                                   dir + "/missing/p.json"});
  EXPECT_EQ(w.exit_code, 2);
  EXPECT_FALSE(file_exists(dir + "/p.svg"));
  EXPECT_EQ(run_varm({"plan"}).exit_code, 2);
  EXPECT_EQ(run_varm({"plan", dir + "/none.yaml"}).exit_code, 2);
}

}  // namespace
}  // namespace varm

// --planner: hybrid by default, local, global, null_space.
namespace varm {
namespace {

TEST(PlanCommandPlanners, HybridEscapesTheDeadlockThatTheLocalPlannerReports) {
  const test::CliRun local = test::run_varm({"plan", scenario("deadlock_escape"), "--planner", "local"});
  EXPECT_EQ(local.exit_code, 1);
  const nlohmann::json l = nlohmann::json::parse(local.out);
  EXPECT_EQ(l["status"], "deadlock");
  EXPECT_EQ(l["planner"], "local");
  // A 60 s bound: the seeded counts end the phases; under ASan on a busy
  // machine the shortening once ran past 5 s.
  const test::CliRun hybrid = test::run_varm({"plan", scenario("deadlock_escape"), "--time-limit", "60"});
  EXPECT_EQ(hybrid.exit_code, 0) << hybrid.err;
  const nlohmann::json h = nlohmann::json::parse(hybrid.out);
  EXPECT_EQ(h["status"], "reached");
  EXPECT_EQ(h["reached"], true);
  EXPECT_EQ(h["planner"], "hybrid");
  EXPECT_EQ(h["planner_status"], "reached_global");
  for (const char* key : {"steps", "path", "end_error", "min_clearance", "time_ms", "phases"})
    EXPECT_TRUE(h.contains(key)) << key;
  EXPECT_EQ(h["phases"][0]["name"], "local");
  EXPECT_EQ(h["phases"][0]["status"], "stalled");  // the hybrid's local phase has the stall rule
}

TEST(PlanCommandPlanners, HybridShortensTheLocalResultWhereItReaches) {
  // The local planner with the hybrid's local options (hybrid_local_defaults), appended to `planner:`.
  const PlannerOptions h_local = hybrid_local_defaults();
  const std::string with_hybrid_options =
      test::temp_file(test::read_text(scenario("fig6a")) + "  stall_steps: " + std::to_string(h_local.stall_steps) +
                      "\n  step_growth: " + format_number(h_local.step_growth) +
                      "\n  mean_avoidance: " + (h_local.mean_avoidance ? "true" : "false") + "\n");
  const nlohmann::json local =
      nlohmann::json::parse(test::run_varm({"plan", with_hybrid_options, "--planner", "local"}).out);
  const test::CliRun r = test::run_varm({"plan", scenario("fig6a")});
  EXPECT_EQ(r.exit_code, 0);
  const nlohmann::json h = nlohmann::json::parse(r.out);
  EXPECT_EQ(h["planner_status"], "reached");
  EXPECT_EQ(h["used_global"], false);
  // The local planner's path, shortened: the same start and end.
  EXPECT_EQ(h["path"].front(), local["path"].front());
  EXPECT_EQ(h["path"].back(), local["path"].back());
  ASSERT_EQ(h["phases"].size(), 2u);
  EXPECT_EQ(h["phases"][0]["name"], "local");
  EXPECT_EQ(h["phases"][1]["name"], "shorten");
}

TEST(PlanCommandPlanners, GlobalAndNullSpaceAndBadNames) {
  const test::CliRun g =
      test::run_varm({"plan", scenario("deadlock_escape"), "--planner", "global", "--global-planner", "prm"});
  EXPECT_EQ(g.exit_code, 0) << g.err;
  EXPECT_EQ(nlohmann::json::parse(g.out)["global_algorithm"], "prm");
  const test::CliRun n = test::run_varm({"plan", scenario("fig6a"), "--planner", "null_space"});
  EXPECT_NE(n.exit_code, 2);
  EXPECT_EQ(nlohmann::json::parse(n.out)["planner"], "null_space");
  EXPECT_EQ(test::run_varm({"plan", scenario("fig6a"), "--planner", "astar"}).exit_code, 2);
  const test::CliRun bad = test::run_varm({"plan", scenario("fig6a"), "--global-planner", "astar"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--global-planner"), std::string::npos) << bad.err;
  EXPECT_EQ(test::run_varm({"plan", scenario("fig6a"), "--time-limit", "0"}).exit_code, 2);
}

// Issue 12's arm near a singularity, with a far disc first and no self-collision:
// obstacles[2] is the nearest.
std::string near_singular_scene(const std::string& bend) {
  return test::temp_file(
      "arm: {planar: {links: {count: 3, length: 0.4}}}\npoints: []\nstart: [0, " + bend +
      ", 0]\ngoal: [1.1, 0]\nobstacles:\n  - {circle: {center: [-1, -1], radius: 0.1}}\n"
      "  - {circle: {center: [0.6, 0.6], radius: 0.1}}\nplanner: {self_collision: false}\n");
}

TEST(PlanCommandPlanners, LocalPlannersNearASingularityEndWithinTheTimeLimit) {
  for (const char* planner : {"local", "null_space"})
    for (const char* bend : {"1e-6", "1e-8"}) {
      SCOPED_TRACE(::testing::Message() << planner << " " << bend);
      const std::string file = near_singular_scene(bend);
      const auto t0 = std::chrono::steady_clock::now();
      const test::CliRun r = run_varm({"plan", file, "--planner", planner, "--time-limit", "2"});
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      EXPECT_NE(r.exit_code, 2) << r.err;
      EXPECT_LT(seconds, 2.0 + 3.0);  // the limit, and a margin for starting and writing
      const nlohmann::json j = nlohmann::json::parse(r.out);
      // What set min_clearance: the nearer disc, by the arm's links (1-based).
      ASSERT_TRUE(j.contains("min_clearance_at")) << r.out;
      EXPECT_EQ(j["min_clearance_at"]["obstacle"], 2);
      EXPECT_GE(j["min_clearance_at"]["link"].get<int>(), 1);
      EXPECT_LE(j["min_clearance_at"]["link"].get<int>(), 3);
      EXPECT_GE(j["min_clearance_at"]["waypoint"].get<double>(), 0.0);
      EXPECT_LE(j["min_clearance_at"]["waypoint"].get<double>(), static_cast<double>(j["path"].size() - 1));
      EXPECT_NE(r.err.find("to obstacles[2])"), std::string::npos) << r.err;
      EXPECT_EQ(j["path_check"]["timed_out"], false);
    }
}

TEST(PlanCommandPlanners, ALimitTooShortEndsTheLocalPlanWithTimeLimit) {
  const test::CliRun r = run_varm({"plan", scenario("arm20"), "--planner", "local", "--time-limit", "1e-9"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "time_limit");
  EXPECT_EQ(j["reached"], false);
}

}  // namespace
}  // namespace varm

// Outputs: all or none, never over the input, "-" for standard output, exit 3
// when the file system fails, SIGTERM while writing leaves the old files whole.
namespace varm {
namespace {

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

TEST(PlanCommandOutputs, AFailingRunLeavesEveryExistingFileAsItWas) {
  const std::string dir = test::temp_dir();
  write_text_file(dir + "/keep.csv", "old csv");
  write_text_file(dir + "/keep.svg", "old svg");
  for (const char* command : {"plan", "simulate"}) {
    SCOPED_TRACE(command);
    const test::CliRun r = run_varm({command, scenario(command == std::string("plan") ? "fig6a" : "fig4a"), "--csv",
                                     dir + "/keep.csv", "--svg", dir + "/keep.svg", "--json", dir + "/nodir/x.json"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find(dir + "/nodir: no such folder"), std::string::npos) << r.err;
    EXPECT_EQ(test::read_text(dir + "/keep.csv"), "old csv");
    EXPECT_EQ(test::read_text(dir + "/keep.svg"), "old svg");
  }
  EXPECT_TRUE(test::files_starting_with(dir, ".varm-").empty());
}

TEST(PlanCommandOutputs, AFullDiskExitsThreeAndChangesNothing) {
  test::TmpfsMount disk("64k");
  VARM_SKIP_UNLESS_MOUNTED(disk.ok(), "mounting a tmpfs");
  const std::string d = disk.dir();
  write_text_file(d + "/p.json", "old json");
  ASSERT_EQ(::chmod((d + "/p.json").c_str(), 0600), 0);
  // The HTML of arm20's local plan (700 kB) is larger than the whole disk.
  const test::CliRun r = run_varm(
      {"plan", scenario("arm20"), "--planner", "local", "--json", d + "/p.json", "--html", d + "/p.html"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  EXPECT_EQ(test::read_text(d + "/p.json"), "old json");
  EXPECT_FALSE(test::file_exists(d + "/p.html"));
  EXPECT_TRUE(test::files_starting_with(d, ".varm-").empty());
  // A small output fits and keeps the file's mode.
  const test::CliRun ok = run_varm({"plan", scenario("fig6a"), "--planner", "local", "--json", d + "/p.json"});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  struct stat st{};
  ASSERT_EQ(::stat((d + "/p.json").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  // bench-scenes into a full disk leaves no scene (and no folder it made) behind.
  const test::CliRun b = run_varm({"bench-scenes", d + "/scenes", "--per-family", "50"});
  EXPECT_EQ(b.exit_code, 3) << b.err;
  EXPECT_FALSE(test::file_exists(d + "/scenes"));
}

TEST(PlanCommandOutputs, ReadOnlyFileSystemAndProcExitThree) {
  const test::CliRun p = run_varm({"plan", scenario("fig6a"), "--json", "/proc/version"});
  EXPECT_EQ(p.exit_code, 3) << p.err;
  EXPECT_NE(p.err.find("/proc does not take new files"), std::string::npos) << p.err;
  test::TmpfsMount disk("64k");
  VARM_SKIP_UNLESS_MOUNTED(disk.ok(), "mounting a tmpfs");
  write_text_file(disk.dir() + "/p.csv", "old");
  VARM_SKIP_UNLESS_MOUNTED(disk.make_read_only(), "remounting the tmpfs read-only");
  const test::CliRun r = run_varm({"simulate", scenario("fig4a"), "--csv", disk.dir() + "/p.csv"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("Read-only file system"), std::string::npos) << r.err;
  EXPECT_EQ(test::read_text(disk.dir() + "/p.csv"), "old");
}

TEST(PlanCommandOutputs, AnOutputOverTheInputOrAnotherOutputIsAUsageError) {
  const std::string dir = test::temp_dir();
  const std::string in = dir + "/scene.yaml";
  write_text_file(in, test::read_text(scenario("fig6a")));
  const test::CliRun r = run_varm({"plan", in, "--json", in});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("other than the input"), std::string::npos) << r.err;
  EXPECT_EQ(test::read_text(in), test::read_text(scenario("fig6a")));
  const test::CliRun two = run_varm({"plan", in, "--json", dir + "/o", "--svg", dir + "/o"});
  EXPECT_EQ(two.exit_code, 2);
  EXPECT_FALSE(test::file_exists(dir + "/o"));
  const test::CliRun sim = run_varm({"simulate", in, "--csv", dir + "/../" + dir.substr(dir.rfind('/') + 1) + "/scene.yaml"});
  EXPECT_EQ(sim.exit_code, 2) << sim.err;
  EXPECT_EQ(test::read_text(in), test::read_text(scenario("fig6a")));
}

TEST(PlanCommandOutputs, DashIsStandardOutputForEveryOutput) {
  const std::string dir = test::temp_dir();
  const test::CliRun j = run_varm({"plan", scenario("fig6a"), "--json", "-", "--svg", dir + "/p.svg"});
  ASSERT_EQ(j.exit_code, 0) << j.err;
  EXPECT_EQ(nlohmann::json::parse(j.out)["status"], "reached");
  EXPECT_FALSE(test::file_exists("-"));
  // Another output on stdout takes the place of plan's JSON.
  const test::CliRun c = run_varm({"plan", scenario("fig6a"), "--csv", "-"});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(c.out.rfind("step,q1,", 0), 0u) << c.out.substr(0, 80);
  EXPECT_EQ(run_varm({"plan", scenario("fig6a"), "--json", "-", "--csv", "-"}).exit_code, 2);
  // /dev/stdout is written in place (not replaced by a file, nor a file named after a pipe).
  const test::CliRun dev = run_varm({"plan", scenario("fig6a"), "--json", "/dev/stdout"});
  ASSERT_EQ(dev.exit_code, 0) << dev.err;
  EXPECT_EQ(nlohmann::json::parse(dev.out)["status"], "reached");
  // simulate as plan: the JSON on stdout without --json, one summary line on stderr.
  const test::CliRun s = run_varm({"simulate", scenario("fig4a")});
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_EQ(nlohmann::json::parse(s.out)["status"], "goal reached");
  EXPECT_EQ(std::count(s.err.begin(), s.err.end(), '\n'), 1) << s.err;
  // The input from stdin.
  const test::CliRun in = run_varm({"plan", "-", "--planner", "local"}, test::read_text(scenario("fig6a")));
  EXPECT_EQ(in.exit_code, 0) << in.err;
  for (const char* command : {"plan", "simulate", "solve", "bench-plan"}) {
    const test::CliRun h = run_varm({command, "--help"});
    EXPECT_NE(h.out.find("- for standard"), std::string::npos) << command;
  }
}

TEST(PlanCommandOutputs, SummariesUseTheOneNumberFormat) {
  const test::CliRun r = run_varm({"plan", scenario("fig6a"), "--planner", "local"});
  ASSERT_EQ(r.exit_code, 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_NE(r.err.find("min clearance " + format_length(j["min_clearance"].get<double>())), std::string::npos)
      << r.err;
  const test::CliRun h = run_varm({"plan", scenario("fig6a")});
  const nlohmann::json hj = nlohmann::json::parse(h.out);
  EXPECT_NE(h.err.find("end error " + format_length(hj["end_error"].get<double>())), std::string::npos) << h.err;
}

TEST(PlanCommandOutputs, PlannerChoicesListEveryNameAndSuggestOne) {
  const test::CliRun p = run_varm({"plan", scenario("fig6a"), "--planner", "loca"});
  EXPECT_EQ(p.exit_code, 2);
  // The registry's names, every one (planning/planner_registry.hpp).
  for (const std::string& name : planner_names()) EXPECT_NE(p.err.find(name), std::string::npos) << name << p.err;
  EXPECT_NE(p.err.find("did you mean \"local\""), std::string::npos) << p.err;
  const test::CliRun g = run_varm({"plan", scenario("fig6a"), "--global-planner", "rrt_conect"});
  EXPECT_NE(g.err.find("did you mean \"rrt_connect\""), std::string::npos) << g.err;
  const test::CliRun b = run_varm({"bench-plan", scenario("fig6a"), "--planners", "locl"});
  EXPECT_EQ(b.exit_code, 2);
  for (const char* name : {"local", "null_space", "hybrid", "rrt_connect", "prm", "kpiece1", "bitrrt", "rrt"})
    EXPECT_NE(b.err.find(name), std::string::npos) << name;
  EXPECT_NE(b.err.find("did you mean \"local\""), std::string::npos) << b.err;
}

TEST(PlanCommandOutputs, SigtermWhileWritingLeavesTheOldFilesWholeAndNoTemporary) {
  // The deadlock scene run for 30000 steps: about 9 MB of JSON and CSV.
  const std::string dir = test::temp_dir();
  std::string text = test::read_text(scenario("deadlock"));
  text.replace(text.find("max_steps: 1000"), 15, "max_steps: 30000");
  text.replace(text.find("deadlock_steps: 40"), 18, "deadlock_steps: 30000");
  const std::string in = dir + "/long.yaml";
  write_text_file(in, text);
  const std::vector<std::string> args = {"plan", in, "--planner", "local", "--json", dir + "/p.json", "--csv",
                                         dir + "/p.csv"};
  int killed_while_writing = 0;
  for (int round = 0; round < 3; ++round) {
    write_text_file(dir + "/p.json", "old json");
    write_text_file(dir + "/p.csv", "old csv");
    const pid_t pid = test::spawn_varm(args);
    ASSERT_GT(pid, 0);
    // Wait until a temporary exists (the run is writing), then a little more on later rounds.
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    bool writing = false;
    int status = 0;
    while (std::chrono::steady_clock::now() < until) {
      if (test::files_starting_with(dir, "").size() > 5) {  // ., .., long.yaml, p.json, p.csv and a temporary
        writing = true;
        break;
      }
      if (::waitpid(pid, &status, WNOHANG) == pid) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (writing) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50 * round));
      ::kill(pid, SIGTERM);
      ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    }
    killed_while_writing += writing && WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM;
    EXPECT_EQ(test::files_starting_with(dir, "").size(), 5u) << "round " << round << ": a temporary was left";
    const std::string json = test::read_text(dir + "/p.json"), csv = test::read_text(dir + "/p.csv");
    const bool old = json == "old json" && csv == "old csv";
    const bool all_new = json != "old json" && csv != "old csv";
    EXPECT_TRUE(old || all_new) << "round " << round << ": a mix of old and new outputs";
    if (all_new) {
      EXPECT_TRUE(nlohmann::json::accept(json));
    }
  }
  EXPECT_GE(killed_while_writing, 1) << "the run never was caught writing";
}

}  // namespace
}  // namespace varm

// Issue 26: a stop by Step 5's margin has its own status; the numbers
// reported are those of the path written; a start that rounding moves past
// the goal tolerance is refused.
namespace varm {
namespace {

TEST(PlanCommandIssue26, AStopByTheMarginIsMarginBlockedWithThePairAndAHint) {
  // One link of 1 m under a disc 2 cm above it; margin 5 cm; Steps 1-3 do not see the disc.
  const std::string in = test::temp_file(
      "name: margin\narm: {planar: {links: {count: 1, length: 1.0}}}\nstart: [0]\ngoal: [0, 1]\n"
      "obstacles: [{circle: {center: [0.8, 0.12], radius: 0.1}}]\n"
      "planner: {margin: 0.05, search_radius: 0.001}\n");
  for (const char* planner : {"local", "null_space"}) {
    const test::CliRun r = run_varm({"plan", in, "--planner", planner});
    EXPECT_EQ(r.exit_code, 1) << planner << ": " << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["status"], "margin_blocked") << planner;
    EXPECT_GT(j["min_clearance"].get<double>(), 0.0);
    EXPECT_EQ(j["blocked_by"]["link"], 1) << planner;
    EXPECT_EQ(j["blocked_by"]["obstacle"], 1) << planner;
    EXPECT_GT(j["blocked_by"]["clearance"].get<double>(), 0.0) << planner;
    EXPECT_NE(j["hint"].get<std::string>().find("planner.margin"), std::string::npos) << planner;
    EXPECT_NE(r.err.find("margin_blocked"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("collision,"), std::string::npos) << r.err;
  }
}

const double kTwoPi = 2 * EIGEN_PI;

std::string fig6a_from(double q1) {
  std::string text = test::read_text(scenario("fig6a"));
  char start[80];
  std::snprintf(start, sizeof start, "start: [%.17g, 0.3", q1);
  text.replace(text.find("start: [0.3, 0.3"), 16, start);
  return text;
}

// The spatial arm: three continuous joints, capsules of 2 cm.
std::string spinning_arm_from(double q1) {
  const std::string dir = test::temp_dir();
  std::ofstream(dir + "/spin.urdf") << R"(<robot name="spin">
  <link name="base"/><link name="l1"/><link name="l2"/><link name="l3"/><link name="tip"/>
  <joint name="j1" type="continuous"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/></joint>
  <joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.3"/><axis xyz="0 1 0"/></joint>
  <joint name="j3" type="continuous"><parent link="l2"/><child link="l3"/><origin xyz="0.3 0 0"/><axis xyz="0 1 0"/></joint>
  <joint name="jt" type="fixed"><parent link="l3"/><child link="tip"/><origin xyz="0.3 0 0"/></joint>
</robot>)";
  char start[80];
  std::snprintf(start, sizeof start, "start: [%.17g, -0.5, 0.8]\n", q1);
  const std::string path = dir + "/spin.yaml";
  std::ofstream(path) << "name: spin\narm: {urdf: spin.urdf, tip_link: tip, link_radius: 0.02}\n" << start
                      << "goal: [0.1, 0.35, 0.4]\nobstacles: [{ground: {z: -0.05}}]\n";
  return path;
}

TEST(PlanCommandIssue26, AStartWhoseRoundingExceedsTheGoalToleranceIsRefused) {
  // 0.3 + 2 pi 1e15: doubles there are 1 rad apart (the issue's "reached,
  // end error 0.38 mm" ended 495 mm from the goal; --planner global 132 mm).
  const double far = 0.3 + kTwoPi * 1e15;
  const std::string planar = test::temp_file(fig6a_from(far));
  const std::string spatial = spinning_arm_from(far);
  for (const std::string& in : {planar, spatial})
    for (const char* planner : {"local", "global", "hybrid", "null_space"}) {
      const std::string json = test::temp_dir() + "/far.json";
      const test::CliRun r = run_varm({"plan", in, "--planner", planner, "--json", json});
      EXPECT_EQ(r.exit_code, 2) << in << " " << planner << ": " << r.err;
      EXPECT_NE(r.err.find("start"), std::string::npos) << r.err;
      EXPECT_NE(r.err.find("1 rad apart"), std::string::npos) << r.err;
      EXPECT_NE(r.err.find("goal tolerance"), std::string::npos) << r.err;
      EXPECT_FALSE(file_exists(json));
    }
}

// end_error, min_clearance and reached describe the waypoints written:
// recomputed here from the JSON's path (unwrapped, as written).
void expect_numbers_of_the_written_path(const std::string& in, const std::string& planner) {
  const test::CliRun r = run_varm({"plan", in, "--planner", planner});
  ASSERT_NE(r.exit_code, 2) << planner << ": " << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const io::Scenario s = io::load_scenario(in);
  std::vector<Eigen::VectorXd> path;
  for (const auto& w : j["path"]) {
    Eigen::VectorXd q(s.arms.dof());
    for (int k = 0; k < q.size(); ++k) q[k] = w[static_cast<size_t>(k)].get<double>();
    path.push_back(q);
  }
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(path.front(), s.start) << planner;
  KinematicsData d(s.arms);
  compute_positions(s.arms, path.back(), d);
  const Eigen::Vector3d end = d.points.col(s.arms.num_points() - 1);
  const double error = s.spatial() ? (end - s.goal_point).norm() : (end.head<2>() - s.goal).norm();
  EXPECT_EQ(j["end_error"].get<double>(), error) << planner;
  EXPECT_EQ(j["reached"].get<bool>(), r.exit_code == 0) << planner;
  if (j["reached"].get<bool>()) {
    EXPECT_LE(error, 0.005) << planner;
  }
}

TEST(PlanCommandIssue26, TheNumbersReportedAreThoseOfThePathWritten) {
  // 2 pi 1e6 turns: kept (doubles there are 1e-9 rad apart), wrapped and shifted back.
  const double turned = 0.3 + kTwoPi * 1e6;
  const std::string planar = test::temp_file(fig6a_from(turned));
  const std::string spatial = spinning_arm_from(turned);
  for (const std::string& in : {planar, spatial})
    for (const char* planner : {"local", "global", "hybrid"}) expect_numbers_of_the_written_path(in, planner);
}

}  // namespace
}  // namespace varm

// `varm plan --trajectory` (issue 30): the timed path of a plan that reached.
namespace varm {
namespace {
namespace trajectory_cli {

// fig6a with velocity and acceleration limits (and `extra` lines), in a folder of its own.
std::string fig6a_with_limits(const std::string& extra = "") {
  const std::string dir = test::temp_dir();
  const std::string path = dir + "/fig6a_limits.yaml";
  write_text_file(path, test::read_text(scenario("fig6a")) +
                            "limits: {velocity: [1, 1.5, 2, 2, 2], acceleration: [3, 4, 5, 6, 6]}\n" + extra);
  return path;
}

const Eigen::Matrix<double, 5, 1> kVelocity = (Eigen::Matrix<double, 5, 1>() << 1, 1.5, 2, 2, 2).finished();
const Eigen::Matrix<double, 5, 1> kAcceleration = (Eigen::Matrix<double, 5, 1>() << 3, 4, 5, 6, 6).finished();

struct Samples {
  std::vector<std::vector<double>> rows;  // t, q, qd, qdd
};

Samples read_csv(const std::string& path, std::string* header) {
  std::istringstream in(test::read_text(path));
  std::string line;
  std::getline(in, line);
  if (header) *header = line;
  Samples s;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    std::string c;
    while (std::getline(cells, c, ',')) row.push_back(std::stod(c));
    s.rows.push_back(row);
  }
  return s;
}

TEST(PlanCommandTrajectory, CsvAndJsonHoldTheSameSamplesWithinTheLimits) {
  const std::string path = fig6a_with_limits("trajectory: {rate: 200}\n");
  const std::string dir = test::temp_dir();
  const test::CliRun r = run_varm({"plan", path, "--planner", "local", "--json", dir + "/p.json", "--trajectory",
                                   dir + "/t.csv", "--html", dir + "/p.html"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("; trajectory "), std::string::npos) << r.err;
  std::string header;
  const Samples s = read_csv(dir + "/t.csv", &header);
  EXPECT_EQ(header, "t,q1,q2,q3,q4,q5,qd1,qd2,qd3,qd4,qd5,qdd1,qdd2,qdd3,qdd4,qdd5");
  ASSERT_GE(s.rows.size(), 2u);
  const nlohmann::json plan = nlohmann::json::parse(test::read_text(dir + "/p.json"));
  ASSERT_EQ(plan["reached"], true);
  const nlohmann::json& path_json = plan["path"];
  for (size_t i = 0; i < s.rows.size(); ++i) {
    const std::vector<double>& row = s.rows[i];
    ASSERT_EQ(row.size(), 16u);
    for (double v : row) ASSERT_TRUE(std::isfinite(v)) << "sample " << i;
    if (i > 0) {
      EXPECT_GT(row[0], s.rows[i - 1][0]);
      EXPECT_LE(row[0] - s.rows[i - 1][0], 1.0 / 200 * (1 + 1e-9));
    }
    for (int k = 0; k < 5; ++k) {
      EXPECT_LE(std::abs(row[6 + k]), kVelocity[k] * (1 + 1e-9)) << "qd, sample " << i << " joint " << k + 1;
      EXPECT_LE(std::abs(row[11 + k]), kAcceleration[k] * (1 + 1e-9)) << "qdd, sample " << i << " joint " << k + 1;
    }
  }
  // From the start at rest to the path's last waypoint at rest.
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(s.rows.front()[1 + k], path_json.front()[k].get<double>(), 1e-12);
    EXPECT_NEAR(s.rows.back()[1 + k], path_json.back()[k].get<double>(), 1e-9);
    EXPECT_NEAR(s.rows.front()[6 + k], 0.0, 1e-12);
    EXPECT_NEAR(s.rows.back()[6 + k], 0.0, 1e-9);
  }
  // The plan's JSON summary; the JSON file: the same numbers as the CSV.
  const nlohmann::json& summary = plan["trajectory"];
  EXPECT_EQ(summary["status"], "ok");
  EXPECT_EQ(summary["samples"].get<size_t>(), s.rows.size());
  EXPECT_EQ(summary["duration"].get<double>(), s.rows.back()[0]);
  EXPECT_LE(summary["deviation"].get<double>(), 0.01);
  const test::CliRun j = run_varm({"plan", path, "--planner", "local", "--trajectory", dir + "/t.json"});
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const nlohmann::json t = nlohmann::json::parse(test::read_text(dir + "/t.json"));
  EXPECT_EQ(t["rate"], 200.0);
  EXPECT_EQ(t["method"], "time_optimal");
  EXPECT_EQ(t["joints"], nlohmann::json({"joint1", "joint2", "joint3", "joint4", "joint5"}));
  EXPECT_EQ(t["limits"]["velocity"][1], 1.5);
  EXPECT_TRUE(t["limits"]["jerk"].is_null());
  ASSERT_EQ(t["t"].size(), s.rows.size());
  for (size_t i = 0; i < s.rows.size(); ++i) {
    ASSERT_EQ(t["t"][i].get<double>(), s.rows[i][0]);
    for (int k = 0; k < 5; ++k) {
      ASSERT_EQ(t["q"][i][k].get<double>(), s.rows[i][1 + k]);
      ASSERT_EQ(t["qd"][i][k].get<double>(), s.rows[i][6 + k]);
      ASSERT_EQ(t["qdd"][i][k].get<double>(), s.rows[i][11 + k]);
    }
  }
  ASSERT_EQ(t["waypoint_times"].size(), static_cast<size_t>(t["waypoints"].get<int>()));
  EXPECT_EQ(t["waypoint_times"].front(), 0.0);
  EXPECT_EQ(t["waypoint_times"].back().get<double>(), t["duration"].get<double>());
  // The animation plays at the trajectory's times.
  const std::string html = test::read_text(dir + "/p.html");
  EXPECT_NE(html.find("\"time\":[0.0,"), std::string::npos);
}

TEST(PlanCommandTrajectory, TheTrapezoidIsNoFasterThanTheTimeOptimal) {
  const std::string dir = test::temp_dir();
  const test::CliRun a = run_varm({"plan", fig6a_with_limits(), "--planner", "local", "--json", dir + "/a.json",
                                   "--trajectory", dir + "/a.csv"});
  const test::CliRun b = run_varm({"plan", fig6a_with_limits("trajectory: {method: trapezoid}\n"), "--planner",
                                   "local", "--json", dir + "/b.json", "--trajectory", dir + "/b.csv"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const double optimal = nlohmann::json::parse(test::read_text(dir + "/a.json"))["trajectory"]["duration"];
  const double trapezoid = nlohmann::json::parse(test::read_text(dir + "/b.json"))["trajectory"]["duration"];
  EXPECT_LE(optimal, trapezoid * (1 + 1e-9));
}

// A jerk limit: the trapezoid's S-curves keep it (by finite differences of
// qdd); the time-optimal method refuses it (BadLimitsOrOptionsExitTwoBeforePlanning).
TEST(PlanCommandTrajectory, TheTrapezoidKeepsAJerkLimit) {
  const std::string dir = test::temp_dir();
  write_text_file(dir + "/jerk.yaml", test::read_text(scenario("fig6a")) +
                                         "limits: {velocity: [1, 1.5, 2, 2, 2], acceleration: [3, 4, 5, 6, 6], "
                                         "jerk: [40, 40, 50, 60, 60]}\ntrajectory: {method: trapezoid}\n");
  const test::CliRun r = run_varm({"plan", dir + "/jerk.yaml", "--planner", "local", "--json", dir + "/p.json",
                                   "--trajectory", dir + "/t.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json t = nlohmann::json::parse(test::read_text(dir + "/t.json"));
  EXPECT_EQ(t["limits"]["jerk"], nlohmann::json({40.0, 40.0, 50.0, 60.0, 60.0}));
  const nlohmann::json& qdd = t["qdd"];
  const nlohmann::json& time = t["t"];
  ASSERT_GE(qdd.size(), 3u);
  const double jerk[] = {40, 40, 50, 60, 60};
  for (size_t i = 1; i < qdd.size(); ++i) {
    const double dt = time[i].get<double>() - time[i - 1].get<double>();
    for (int k = 0; k < 5; ++k) {
      // A sample spacing holds at most jerk * dt of change in qdd (and a corner of the S-curve inside it).
      EXPECT_LE(std::abs(qdd[i][k].get<double>() - qdd[i - 1][k].get<double>()), jerk[k] * dt * (1 + 1e-6) + 1e-9)
          << "sample " << i << " joint " << k + 1;
    }
  }
}

TEST(PlanCommandTrajectory, APlanThatDidNotReachWritesNoTrajectory) {
  const std::string dir = test::temp_dir();
  write_text_file(dir + "/deadlock.yaml", test::read_text(scenario("deadlock")) +
                                              "limits: {velocity: [1, 1, 1, 1, 1], acceleration: [1, 1, 1, 1, 1]}\n");
  write_text_file(dir + "/t.csv", "old");
  const test::CliRun r = run_varm({"plan", dir + "/deadlock.yaml", "--planner", "local", "--trajectory",
                                   dir + "/t.csv", "--json", dir + "/p.json"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("no trajectory: the plan did not reach its goal"), std::string::npos) << r.err;
  EXPECT_EQ(test::read_text(dir + "/t.csv"), "old");
  EXPECT_TRUE(nlohmann::json::parse(test::read_text(dir + "/p.json"))["trajectory"].is_null());
  EXPECT_TRUE(test::files_starting_with(dir, ".varm-").empty());
}

TEST(PlanCommandTrajectory, BadLimitsOrOptionsExitTwoBeforePlanning) {
  const std::string dir = test::temp_dir();
  struct Case {
    std::string scenario, out, message;
  };
  write_text_file(dir + "/no_limits.yaml", test::read_text(scenario("fig6a")));
  const std::vector<Case> cases = {
      {dir + "/no_limits.yaml", dir + "/t.csv", "limits.velocity: expected a velocity limit for every joint"},
      {fig6a_with_limits("trajectory: {rate: 0}\n"), dir + "/t.csv", "trajectory.rate (line"},
      {fig6a_with_limits(), dir + "/t.txt", "--trajectory: expected a file name ending in .csv or .json"},
      {fig6a_with_limits(), "-", "--trajectory: expected a file name ending in .csv or .json"},
      {fig6a_with_limits(), dir + "/nodir/t.csv", "--trajectory: expected a file in an existing folder"},
  };
  write_text_file(dir + "/acc.yaml", test::read_text(scenario("fig6a")) + "limits: {velocity: [1, 1, 1, 1, 1]}\n");
  write_text_file(dir + "/jerk.yaml", test::read_text(scenario("fig6a")) +
                                         "limits: {velocity: [1, 1, 1, 1, 1], acceleration: [1, 1, 1, 1, 1], "
                                         "jerk: [9, 9, 9, 9, 9]}\n");
  std::vector<Case> all = cases;
  all.push_back({dir + "/jerk.yaml", dir + "/t.csv", "limits.jerk: expected no jerk limit"});
  all.push_back({dir + "/acc.yaml", dir + "/t.csv",
                 "limits.acceleration: expected an acceleration limit for every joint (limits.acceleration: [one per "
                 "joint]), found none for joint 1"});
  for (const Case& c : all) {
    const test::CliRun r = run_varm({"plan", c.scenario, "--trajectory", c.out, "--json", dir + "/p.json"});
    EXPECT_EQ(r.exit_code, 2) << c.message << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(file_exists(dir + "/p.json"));
    EXPECT_FALSE(file_exists(dir + "/t.csv"));
  }
}

TEST(PlanCommandTrajectory, AnUnwritableTrajectoryExitsThree) {
  const std::string dir = test::temp_dir();
  const test::CliRun r = run_varm({"plan", fig6a_with_limits(), "--planner", "local", "--json", dir + "/p.json",
                                   "--trajectory", "/proc/t.csv"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("/proc does not take new files"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(dir + "/p.json"));
}

}  // namespace trajectory_cli
}  // namespace
}  // namespace varm
