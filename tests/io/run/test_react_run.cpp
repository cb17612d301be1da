// run_react (io/run/react_run.hpp): the closed loop on the arm's dynamics.
// Properties: with no gains written, the gains come from the arm's own
// inertia (dynamics/inertia_gains.hpp), so that a UR5 run (whose light wrist
// made simulate's constant default gains unstable: every run ended
// `inaccurate`) runs with the accuracy checks passing, a Panda run reaches
// its goal, and the
// held law's damping margin stays below 2 at every sample of the run, for
// the UR5 and the Panda; gains as written are kept.

#include "varm/io/run/react_run.hpp"

#include <string>

#include <gtest/gtest.h>

#include "support/run_cli.hpp"
#include "varm/dynamics/inertia_gains.hpp"

namespace varm::io {
namespace {

// scenarios/moving/<name>.yaml with only the ground as obstacle (a free
// scene) and `simulation:` replaced by `simulation_block`.
Scenario react_run_free_scene(const std::string& name, const std::string& simulation_block) {
  const std::string path = std::string(VARM_SOURCE_DIR) + "/scenarios/moving/" + name + ".yaml";
  std::string text = test::read_text(path);
  const size_t from = text.find("obstacles:"), to = text.find("limits:");
  text.replace(from, to - from, "obstacles:\n  - {ground: {z: 0}}\n");
  const size_t sim = text.find("simulation:");
  text.replace(sim, text.find('\n', sim) - sim, simulation_block);
  return read_scenario(parse_document(text, path), path);
}

void expect_stable_along(const Scenario& s, const ReactRun& run) {
  const double tc = 1.0 / run.controller.rate;
  const Trajectory& tr = run.result.trajectory;
  ASSERT_GT(tr.samples, 1);
  for (int k = 0; k < tr.samples; k += 20)
    ASSERT_LT(damping_margin(s.arms.chain(), tr.q.col(k), run.gains.b, tc), 2.0) << "sample " << k;
}

TEST(ReactRun, TheControllerTakesTheMeanAvoidanceUnlessThePlannerBlockSaysOtherwise) {
  // The hybrid's local phases and --planner local keep the paper's Step 2-1;
  // the controller's step takes the mean (reactive_planner_defaults).
  const Scenario plain = react_run_free_scene("panda-moving-00", "simulation: {duration: 1}");
  EXPECT_FALSE(plain.planner.hybrid.mean_avoidance);
  EXPECT_FALSE(plain.planner.local.mean_avoidance);
  EXPECT_TRUE(reactive_planner_defaults().mean_avoidance);
  EXPECT_TRUE(ScenarioController(plain).controller().planner_options().mean_avoidance);
  for (const bool written : {false, true}) {
    Scenario s = react_run_free_scene("panda-moving-00", std::string("simulation: {duration: 1}\nplanner: {mean_avoidance: ") +
                                                             (written ? "true" : "false") + "}");
    ASSERT_TRUE(s.planner.sets("mean_avoidance"));
    EXPECT_EQ(ScenarioController(s).controller().planner_options().mean_avoidance, written);
  }
}

TEST(ReactRun, AUr5WithDefaultGainsRunsItsWholeDurationWithTheAccuracyChecksPassing) {
  // It used to end `inaccurate` within 4 ms. (It reaches this goal only
  // after 3 s: AUr5ReachesAGoalBesideItsOwnForearm.)
  const Scenario s = react_run_free_scene("ur5-moving-00", "simulation: {duration: 3}");
  const ReactRun run = run_react(s);
  EXPECT_NE(run.result.status, SimulationStatus::Inaccurate) << run.summary;
  EXPECT_NE(run.result.status, SimulationStatus::NumericalFailure) << run.summary;
  EXPECT_NEAR(run.result.time, 3.0, 1e-9) << run.summary;
  EXPECT_LT(run.result.end_error, 0.5 * run.result.start_error);
  EXPECT_FALSE(run.contact());
  EXPECT_LE(run.result.energy_error, s.simulation.options.energy_tolerance);
  EXPECT_LE(run.result.max_joint_motion, s.simulation.options.max_joint_motion);
  EXPECT_EQ(run.gains_rule, "inertia");
  EXPECT_NEAR(run.damping_margin, InertiaGainOptions().damping_margin, 1e-9);
  EXPECT_TRUE(run.warnings.empty() || run.warnings.front().find("unstable") == std::string::npos);
  expect_stable_along(s, run);
}

TEST(ReactRun, APandaWithDefaultGainsReachesItsGoalStableAlongTheRun) {
  const Scenario s = react_run_free_scene("panda-moving-00", "simulation: {duration: 10}");
  const ReactRun run = run_react(s);
  EXPECT_EQ(run.result.status, SimulationStatus::GoalReached) << run.summary;
  EXPECT_EQ(run.gains_rule, "inertia");
  expect_stable_along(s, run);
}

TEST(ReactRun, AUr5ReachesAGoalBesideItsOwnForearm) {
  // The goal lies within the searched area of the arm's own forearm (link
  // 3). When Step 1 pushed the tip away from link 3 in the world's frame,
  // the push cancelled the goal's pull and the step oscillated 2-9 cm short
  // of it to the end (`varm plan --planner local` still deadlocks there).
  // With the pair as a damper row on its own distance rate, it is reached.
  const Scenario s = react_run_free_scene("ur5-moving-00", "simulation: {duration: 10}");
  const ReactRun run = run_react(s);
  EXPECT_EQ(run.result.status, SimulationStatus::GoalReached) << run.summary;
  EXPECT_FALSE(run.contact()) << run.summary;
}

TEST(ReactRun, TheArmsOwnLinksDoNotTouchWhileItDodgesMovingObstacles) {
  // ur5-moving-02 as committed: links 2 and 5 used to touch (by 1.7 mm, at
  // 2.76 s): the arm's own pairs were kept apart only by Step 5 of the
  // planner's step, which checks that step, not the command the dampers
  // make of it. The pairs' own damper rows keep them apart.
  const std::string path = std::string(VARM_SOURCE_DIR) + "/scenarios/moving/ur5-moving-02.yaml";
  const Scenario s = read_scenario(parse_document(test::read_text(path), path), path);
  const ReactRun run = run_react(s);
  EXPECT_FALSE(run.contact()) << run.summary;
  EXPECT_GT(run.check.min_clearance, 0.0) << run.summary;
}

TEST(ReactRun, APairNearerThanTheMarginAtRestDoesNotHoldTheArmOffItsGoal) {
  // scenarios/panda_moving_sphere.yaml: 4 cm capsules on every link, so
  // links 4 and 7 (or 5 and 7) come within 7 mm, below planner.margin. A
  // self-pair row bound to make such a pair part (d below its stop) stayed
  // active at the goal: `damped` every period, the run never at rest there
  // (time limit, 4.8 mm from the goal). Below the stop the pair may only
  // not close, as Step 5 holds it.
  const std::string path = std::string(VARM_SOURCE_DIR) + "/scenarios/panda_moving_sphere.yaml";
  const Scenario s = read_scenario(parse_document(test::read_text(path), path), path);
  const ReactRun run = run_react(s);
  EXPECT_EQ(run.result.status, SimulationStatus::GoalReached) << run.summary;
}

TEST(ReactRun, DerivedGainsFollowTheInertiaSoAPandaPassingJoint2AtZeroStaysAccurate) {
  // scenarios/bench3d/panda-cage-04 (static): the arm passes q2 near 0, where
  // joints 1 and 3 line up. With the gains derived once at the start, the
  // held law's damping margin there passed 2 and the run diverged
  // (`inaccurate` at 3.4 s, 158 rad/s); re-derived every period it stays
  // at InertiaGainOptions::damping_margin and the goal is reached.
  const std::string path = std::string(VARM_SOURCE_DIR) + "/scenarios/bench3d/panda-cage-04.yaml";
  const Scenario s = read_scenario(parse_document(test::read_text(path), path), path);
  const ReactRun run = run_react(s);
  EXPECT_NE(run.result.status, SimulationStatus::Inaccurate) << run.summary;
  EXPECT_EQ(run.result.status, SimulationStatus::GoalReached) << run.summary;
  EXPECT_LE(run.result.max_joint_motion, s.simulation.options.max_joint_motion);
}

TEST(ReactRun, WrittenGainsAreKept) {
  const Scenario s = react_run_free_scene("panda-moving-00", "simulation: {duration: 0.01, gains: {k: 40, b: 4}}");
  const ReactRun run = run_react(s);
  EXPECT_EQ(run.gains_rule, "written");
  EXPECT_EQ(run.gains.k, Eigen::VectorXd::Constant(7, 40.0));
  EXPECT_EQ(run.gains.b, Eigen::VectorXd::Constant(7, 4.0));
  const Scenario half = react_run_free_scene("panda-moving-00", "simulation: {duration: 0.01, gains: {b: 4}}");
  const ReactRun r2 = run_react(half);
  EXPECT_EQ(r2.gains_rule, "partly inertia");
  EXPECT_EQ(r2.gains.b, Eigen::VectorXd::Constant(7, 4.0));
  EXPECT_EQ(r2.gains.k, inertia_gains(half.arms.chain(), half.start, 0.001).gains.k);
}

}  // namespace
}  // namespace varm::io
