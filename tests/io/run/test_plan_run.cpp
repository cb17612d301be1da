// run_plan and its writers (io/run/plan_run.hpp): the JSON agrees with the run's
// PlanResult and with what `varm plan` prints, bad options are InputErrors
// naming the CLI's option, and the library prints nothing itself.

#include "varm/io/run/plan_run.hpp"
#include "varm/planning/planner_registry.hpp"
#include "varm/planning/planar.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"
#include "support/sanitize.hpp"
#include "varm/error.hpp"
#include "varm/io/read/planner_io.hpp"

namespace varm::io {
namespace {

std::string plan_run_scenario_path(const std::string& name) {
  return std::string(VARM_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

/// The wall times removed (top level and phases): the only content that may differ between two runs.
nlohmann::json plan_run_without_times(nlohmann::json j) {
  j.erase("time_ms");
  if (j.contains("phases"))
    for (nlohmann::json& p : j["phases"]) p.erase("time_ms");
  return j;
}

/// Every "<number> ms" (wall times in the summary line) as "T ms".
std::string plan_run_without_ms(const std::string& text) {
  static const std::regex ms("[-+.0-9e]+ ms");
  return std::regex_replace(text, ms, "T ms");
}

/// The field of the InputError that `f` throws, without its " (line N)" ("" when it throws none).
template <class F>
std::string plan_run_error_field(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.field().substr(0, e.field().find(" (line "));
  }
  return "";
}

/// A planar scenario, parsed from text; `extra` is appended to the document.
Scenario plan_run_planar(const std::string& extra = "") {
  return read_scenario(parse_document(R"(
arm: {planar: {links: {count: 3, length: 0.4}}}
points: []
task: [x, y]
start: [0.1, 0.1, 0.1]
goal: [0.5, 0.5]
)" + extra, "s.yaml"), "s.yaml");
}

/// The spatial panda_reach scenario with `extra` appended.
Scenario plan_run_panda(const std::string& extra) {
  const std::string path = plan_run_scenario_path("panda_reach");
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return read_scenario(parse_document(text.str() + extra, path), path);
}

TEST(PlanRun, JsonAgreesWithTheResultForEveryPlanner) {
  for (const char* name : {"fig6a", "deadlock"})
    for (const char* planner : {"local", "null_space", "hybrid", "global"}) {
      SCOPED_TRACE(std::string(name) + " " + planner);
      const Scenario s = load_scenario(plan_run_scenario_path(name));
      PlanRunOptions o;
      o.planner = planner;
      const PlanRun run = run_plan(s, o);
      const nlohmann::json j = nlohmann::json::parse(plan_run_json(s, run));
      EXPECT_EQ(j["planner"], planner);
      EXPECT_EQ(j["reached"].get<bool>(), run.result.reached());
      EXPECT_EQ(run.reached(), run.result.reached());
      EXPECT_EQ(j["status"] == "reached", run.result.reached());
      EXPECT_EQ(j["path"].size(), run.result.path.size());
      // The hybrid result is there exactly when a hybrid or global planner ran, and it is the plan.
      const bool hybrid = std::string(planner) == "hybrid" || std::string(planner) == "global";
      ASSERT_EQ(run.hybrid.has_value(), hybrid);
      if (hybrid) {
        EXPECT_EQ(run.hybrid->plan.path.size(), run.result.path.size());
        EXPECT_EQ(j["planner_status"], to_string(run.hybrid->status));
        EXPECT_EQ(j["phases"].size(), run.hybrid->phases.size());
      } else {
        EXPECT_EQ(j["status"], to_string(run.result.status));
      }
      EXPECT_FALSE(run.summary.empty());
    }
}

TEST(PlanRun, JsonAndCsvEqualWhatTheCliPrints) {
  for (const char* name : {"fig6a", "deadlock", "wall_gap"})
    for (const char* planner : {"local", "null_space", "hybrid"}) {
      SCOPED_TRACE(std::string(name) + " " + planner);
      const std::string path = plan_run_scenario_path(name);
      const Scenario s = load_scenario(path);
      PlanRunOptions o;
      o.planner = planner;
      const PlanRun run = run_plan(s, o);
      const test::CliRun cli = test::run_varm({"plan", path, "--planner", planner});
      ASSERT_EQ(cli.exit_code, run.reached() ? 0 : 1) << cli.err;
      EXPECT_EQ(plan_run_without_times(nlohmann::json::parse(plan_run_json(s, run))),
                plan_run_without_times(nlohmann::json::parse(cli.out)));
      // The CSV has no times: byte for byte.
      std::ostringstream csv;
      write_plan_run_csv(csv, s, run);
      EXPECT_EQ(csv.str(), test::run_varm({"plan", path, "--planner", planner, "--csv", "-"}).out);
      // The stderr line is the summary (local planners end it with the time: compared up to it).
      EXPECT_EQ(plan_run_without_ms("varm plan: " + s.name + ": " + run.summary + "\n"),
                plan_run_without_ms(cli.err));
    }
}

// The joint limits hold on every waypoint of benchmark plans: the first scene
// of each 3D family, both arms, the local and the hybrid planner (the judge:
// the chain's limits, not the planner's own check).
TEST(PlanRun, EveryWaypointOfTheBenchmarkPlansLiesWithinTheJointLimits) {
  int waypoints = 0;
  const std::vector<std::string> families = {"bookshelf", "box", "cage", "tabletop", "window"};
  for (const char* arm : {"panda", "ur5"})
    for (size_t f = 0; f < static_cast<size_t>(test::sized(5, 1)); ++f) {  // ASan: one family
      const std::string& family = families[f];
      const std::string path = std::string(VARM_SOURCE_DIR) + "/scenarios/bench3d/" + arm + "-" + family + "-00.yaml";
      const Scenario s = load_scenario(path);
      for (const char* planner : {"local", "hybrid"}) {
        PlanRunOptions o;
        o.planner = planner;
        o.time_limit = 10.0;
        const PlanRun run = run_plan(s, o);
        const Chain& chain = s.arms.chain();
        for (const Eigen::VectorXd& q : run.result.path) {
          ++waypoints;
          for (int k = 0; k < chain.dof(); ++k)
            if (const auto& lim = chain.link(k).limits) {
              ASSERT_GE(q[k], lim->lower) << path << " " << planner << " joint " << k + 1;
              ASSERT_LE(q[k], lim->upper) << path << " " << planner << " joint " << k + 1;
            }
        }
      }
    }
  EXPECT_GT(waypoints, test::sized(100, 10));
}

TEST(PlanRun, BadOptionsNameTheCliOption) {
  const Scenario s = plan_run_planar();
  PlanRunOptions bad_planner;
  bad_planner.planner = "hybird";
  EXPECT_EQ(plan_run_error_field([&] { run_plan(s, bad_planner); }), "--planner");
  try {
    run_plan(s, bad_planner);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean \"hybrid\""), std::string::npos) << e.what();
  }
  PlanRunOptions bad_global;
  bad_global.global_planner = "rrt_star";
  EXPECT_EQ(plan_run_error_field([&] { run_plan(s, bad_global); }), "--global-planner");
  // Infinity as the command line's --time-limit inf (Python's time_limit=inf: the same check).
  for (double t : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    PlanRunOptions bad_time;
    bad_time.time_limit = t;
    EXPECT_EQ(plan_run_error_field([&] { run_plan(s, bad_time); }), "--time-limit") << t;
  }
  // Every listed choice is accepted by the check.
  for (const std::string& p : planner_names()) {
    PlanRunOptions ok;
    ok.planner = p;
    EXPECT_NO_THROW(check_plan_run_options(ok)) << p;
  }
  for (const std::string& g : kPlanRunGlobalPlanners) {
    PlanRunOptions ok;
    ok.global_planner = g;
    EXPECT_NO_THROW(check_plan_run_options(ok)) << g;
  }
}

TEST(PlanRun, ScenarioErrorsNameTheirField) {
  // A goal beyond the planar arm's reach (1.2 m).
  EXPECT_EQ(plan_run_error_field([] {
              run_plan(read_scenario(parse_document(R"(
arm: {planar: {links: {count: 3, length: 0.4}}}
points: []
task: [x, y]
start: [0.1, 0.1, 0.1]
goal: [2, 0]
)", "s.yaml"), "s.yaml"));
            }),
            "goal");
  EXPECT_EQ(plan_run_error_field([] { run_plan(plan_run_planar("planner: {step: -1}\n")); }), "planner.step");
  // Spatial arms: the planar collision keys are refused.
  for (const char* key : {"link_radius", "self_collision"})
    EXPECT_EQ(plan_run_error_field(
                  [&] { run_plan(plan_run_panda("planner: {" + std::string(key) + ": 0.01}\n")); }),
              "planner." + std::string(key))
        << key;
}

// The time limit is the run's deadline, not a planner option: the section
// reads the same whatever it is.
TEST(PlanRun, PlannerSectionIsReadWhateverTheTimeLimit) {
  PlanRunOptions o;
  const Scenario s = plan_run_planar("planner: {step: 0.01}\n");
  for (double limit : {0.25, 1e12}) {
    o.time_limit = limit;
    EXPECT_EQ(read_plan_run_planner(s, o).step, 0.01);
    EXPECT_EQ(run_plan(s, o).planner.step, 0.01);
  }
  // The planar keys are read on planar arms and refused on spatial ones by the same function.
  EXPECT_EQ(read_plan_run_planner(plan_run_planar("planner: {link_radius: 0.01}\n"), o).link_radius, 0.01);
  EXPECT_EQ(plan_run_error_field([&] { read_plan_run_planner(plan_run_panda("planner: {link_radius: 0.01}\n"), o); }),
            "planner.link_radius");
}

TEST(PlanRun, WritersFollowTheArm) {
  const Scenario s = load_scenario(plan_run_scenario_path("fig6a"));
  PlanRunOptions o;
  o.planner = "local";
  const PlanRun run = run_plan(s, o);
  EXPECT_FALSE(run.world().spatial());
  EXPECT_FALSE(run.scene.has_value());
  EXPECT_NE(plan_run_svg(s, run, true).find("<svg"), std::string::npos);
  EXPECT_NE(plan_run_html(s, run).find("<html"), std::string::npos);
  // A spatial run has no SVG; its world is the scene's.
  PlanRun spatial = run;
  spatial.scene = read_spatial_scene(plan_run_panda(""));
  EXPECT_TRUE(spatial.world().spatial());
  EXPECT_EQ(plan_run_error_field([&] { plan_run_svg(s, spatial); }), "--svg");
}

TEST(PlanRun, TheHybridReadsThePlannerBlockOverItsOwnDefaults) {
  PlanRunOptions o;
  o.planner = "local";  // the paper's planner: no stall rule, the fixed step
  const PlannerOptions local = read_plan_run_planner(plan_run_planar(), o);
  EXPECT_EQ(local.stall_steps, 0);
  EXPECT_EQ(local.step_growth, 1.0);
  o.planner = "hybrid";
  const PlannerOptions hybrid = read_plan_run_planner(plan_run_planar(), o);
  EXPECT_EQ(hybrid.stall_steps, hybrid_local_defaults().stall_steps);
  EXPECT_EQ(hybrid.step_growth, hybrid_local_defaults().step_growth);
  EXPECT_GT(hybrid.stall_steps, 0);
  // `planner:` turns them off for the hybrid too.
  const PlannerOptions off =
      read_plan_run_planner(plan_run_planar("planner: {stall_steps: 0, step_growth: 1}\n"), o);
  EXPECT_EQ(off.stall_steps, 0);
  EXPECT_EQ(off.step_growth, 1.0);
}

TEST(PlanRun, MovingObstaclesArePlannedAmongWhereTheyAreAtTimeZeroWithAWarning) {
  // fig6a with its first disc moving: the same plan as the file's, and a warning.
  std::string text = test::read_text(plan_run_scenario_path("fig6a"));
  const std::string disc = "{circle: {center: [0.6, 1.05], radius: 0.12}}";
  ASSERT_NE(text.find(disc), std::string::npos);
  text.replace(text.find(disc), disc.size(), "{circle: {center: [0.6, 1.05], radius: 0.12, velocity: [0.5, 0]}}");
  const Scenario moving = read_scenario(parse_document(text, "moving.yaml"), "moving.yaml");
  const Scenario still = load_scenario(plan_run_scenario_path("fig6a"));
  const PlanRun a = run_plan(moving, {}), b = run_plan(still, {});
  ASSERT_EQ(a.warnings.size(), b.warnings.size() + 1);
  EXPECT_NE(a.warnings.back().find("obstacles[1] moves (velocity)"), std::string::npos) << a.warnings.back();
  EXPECT_NE(a.warnings.back().find("`varm plan` takes every obstacle where it is at t = 0"), std::string::npos);
  EXPECT_EQ(a.result.path.size(), b.result.path.size());
}

TEST(PlanRun, PrintsNothingItself) {
  const Scenario s = load_scenario(plan_run_scenario_path("deadlock"));
  std::ostringstream err, out;
  std::streambuf* old_err = std::cerr.rdbuf(err.rdbuf());
  std::streambuf* old_out = std::cout.rdbuf(out.rdbuf());
  const PlanRun run = run_plan(s, {});
  std::cerr.rdbuf(old_err);
  std::cout.rdbuf(old_out);
  EXPECT_EQ(err.str(), "");
  EXPECT_EQ(out.str(), "");
  EXPECT_FALSE(run.summary.empty());
}

}  // namespace
}  // namespace varm::io
