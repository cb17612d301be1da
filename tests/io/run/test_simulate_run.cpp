// run_simulate and its writers (io/run/simulate_run.hpp): the JSON agrees with the
// run's SimulationResult and equals what `varm simulate` prints, the warnings
// are returned (the CLI prints them), and the library prints nothing itself.

#include "varm/io/run/simulate_run.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"
#include "support/sanitize.hpp"
#include "varm/error.hpp"

namespace varm::io {
namespace {

std::string simulate_run_scenario_path(const std::string& name) {
  return std::string(VARM_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

/// A one-link planar arm whose gains Tc K/B = 0.001 * 1000 / 0.2 = 5 are predicted unstable (not below 2).
const char* const kSimulateRunUnstable = R"(
arm: {planar: {links: {count: 2, length: 0.4, mass: 0.5, com: 0.2, inertia: 0.0067}}}
points: []
task: [x, y]
start: [0.3, 0.3]
goal: [0.5, 0.3]
simulation:
  duration: 0.05
  gains: {k: 1000, b: 0.2}
  gravity: false
)";

TEST(SimulateRun, MovingObstaclesAreTakenAtTimeZeroWithAWarning) {
  std::string text = test::read_text(simulate_run_scenario_path("panda_moving_sphere"));
  // The scenario's URDF is relative to scenarios/.
  const Scenario s = read_scenario(parse_document(text, simulate_run_scenario_path("panda_moving_sphere")),
                                   simulate_run_scenario_path("panda_moving_sphere"));
  ASSERT_TRUE(s.motions.any_moving());
  const SimulateRun run = run_simulate(s);
  const auto w = std::find_if(run.warnings.begin(), run.warnings.end(),
                              [](const std::string& x) { return x.find("`varm simulate` takes every obstacle") != std::string::npos; });
  ASSERT_NE(w, run.warnings.end());
  EXPECT_NE(w->find("obstacles[2] moves (velocity) and 1 more move"), std::string::npos) << *w;
}

TEST(SimulateRun, JsonAgreesWithTheResultAndTheCli) {
  // Under ASan + UBSan one planar and the spatial scene (each simulated
  // twice: here and by the CLI; the slowest ASan test with fig4b too).
  for (const char* name : {"fig4a", "fig4b", "panda_reach"}) {
    if (test::kSanitized && std::string(name) == "fig4b") continue;
    SCOPED_TRACE(name);
    const std::string path = simulate_run_scenario_path(name);
    const Scenario s = load_scenario(path);
    const SimulateRun run = run_simulate(s);
    const std::string text = simulate_run_json(s, run);
    const nlohmann::json j = nlohmann::json::parse(text);
    EXPECT_EQ(j["reached"].get<bool>(), run.result.reached);
    EXPECT_EQ(j["status"], to_string(run.result.status));
    EXPECT_EQ(run.reached(), run.result.reached);
    EXPECT_EQ(run.scene.has_value(), s.spatial());
    if (run.scene) {
      EXPECT_EQ(j["collision_geometry"], run.scene->geometry);
      EXPECT_EQ(j["min_clearance_between"], run.min_clearance_between);
      // The pair is named exactly when the clearance is finite.
      EXPECT_EQ(run.min_clearance_between.is_null(), !std::isfinite(run.result.min_clearance));
    } else {
      EXPECT_FALSE(j.contains("collision_geometry"));
      EXPECT_TRUE(run.min_clearance_between.is_null());
    }
    // The simulation is deterministic and its outputs hold no wall time: byte for byte.
    // One CLI run writes both (under ASan a spatial simulation takes seconds).
    const std::string dir = test::temp_dir();
    const test::CliRun cli = test::run_varm({"simulate", path, "--json", dir + "/run.json", "--csv", dir + "/run.csv"});
    EXPECT_EQ(cli.exit_code, run.reached() ? 0 : 1) << cli.err;
    EXPECT_EQ(text, test::read_text(dir + "/run.json"));
    EXPECT_EQ(simulate_run_csv(run), test::read_text(dir + "/run.csv"));
    // The last stderr line is the summary; every run warning is printed before it.
    EXPECT_NE(cli.err.find("varm simulate: " + s.name + ": " + run.summary + "\n"), std::string::npos) << cli.err;
    for (const std::string& w : run.warnings)
      EXPECT_NE(cli.err.find("varm: warning: " + w + "\n"), std::string::npos) << w;
  }
}

TEST(SimulateRun, WarningsAreReturnedNotPrinted) {
  const Scenario s = read_scenario(parse_document(kSimulateRunUnstable, "u.yaml"), "u.yaml");
  std::ostringstream err, out;
  std::streambuf* old_err = std::cerr.rdbuf(err.rdbuf());
  std::streambuf* old_out = std::cout.rdbuf(out.rdbuf());
  const SimulateRun run = run_simulate(s);
  std::cerr.rdbuf(old_err);
  std::cout.rdbuf(old_out);
  EXPECT_EQ(err.str(), "");
  EXPECT_EQ(out.str(), "");
  bool predicted = false;
  for (const std::string& w : run.warnings) predicted = predicted || w.find("Tc max K_j/B_j") != std::string::npos;
  EXPECT_TRUE(predicted);
  // The result's own warnings are all among the run's.
  for (const std::string& w : run.result.warnings)
    EXPECT_NE(std::find(run.warnings.begin(), run.warnings.end(), w), run.warnings.end()) << w;
}

TEST(SimulateRun, SpatialObstaclesWarnAndPlanarArmsHaveNoViewer) {
  const Scenario panda = load_scenario(simulate_run_scenario_path("panda_reach"));
  const SimulateRun spatial = run_simulate(panda);
  ASSERT_TRUE(spatial.scene.has_value());
  ASSERT_FALSE(spatial.scene->shapes.empty());
  // First the scene's (the hand, the fingers and the base are not in link_radius capsules), then the obstacles'.
  ASSERT_EQ(spatial.warnings.size(), 2u);
  EXPECT_EQ(spatial.warnings[0].rfind("arm.urdf (", 0), 0u) << spatial.warnings[0];
  EXPECT_EQ(spatial.warnings[1].rfind("obstacles: ", 0), 0u) << spatial.warnings[1];
  EXPECT_NE(simulate_run_html(panda, spatial).find("varm-data"), std::string::npos);

  const Scenario planar = load_scenario(simulate_run_scenario_path("fig4a"));
  const SimulateRun flat = run_simulate(planar);
  try {
    simulate_run_html(planar, flat);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--html");
  }
  EXPECT_NE(simulate_run_svg(planar, flat).find("<svg"), std::string::npos);
}

// The `simulation:` block is read with the scenario (issue 28): the error comes at load.
TEST(SimulateRun, BadSimulationNamesItsField) {
  try {
    const Scenario s = read_scenario(
        parse_document(std::string(kSimulateRunUnstable) + "  step: -1\n", "u.yaml"), "u.yaml");
    run_simulate(s);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field().rfind("simulation.step (line ", 0), 0u) << e.field();
  }
}

}  // namespace
}  // namespace varm::io
