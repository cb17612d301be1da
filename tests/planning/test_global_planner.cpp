// The OMPL joint-space planner with varm's collision checking: every path it
// reports passes the final whole-path check, starts at the start and ends on
// a goal configuration; it solves the scene where the local planner
// deadlocks; its failures are statuses.

#include "varm/planning/global_planner.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "support/planning_scenes.hpp"
#include "varm/error.hpp"
#include "varm/planning/goal_configurations.hpp"
#include "varm/planning/path_metrics.hpp"
#include "varm/planning/planner.hpp"
#include "varm/planning/planar.hpp"

namespace varm {
namespace {

void expect_sound(const test::PlanningScene& s, const std::vector<Eigen::VectorXd>& goals,
                  const GlobalPlanResult& r) {
  ASSERT_TRUE(r.solved()) << to_string(r.status);
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_EQ(r.path.front(), s.start);
  ASSERT_GE(r.goal_index, 0);
  // On the goal configuration; a periodic joint in the turn nearest the start's.
  const Eigen::VectorXd& g = goals[static_cast<size_t>(r.goal_index)];
  EXPECT_LE((wrap_angles(s.arms.chain(), r.path.back()) - wrap_angles(s.arms.chain(), g)).cwiseAbs().maxCoeff(), 1e-9);
  for (int k = 0; k < s.arms.dof(); ++k) {
    if (!s.arms.chain().link(k).limits) {
      EXPECT_LE(std::abs(r.path.back()[k] - s.start[k]), EIGEN_PI + 1e-9);
    }
  }
  EXPECT_TRUE(check_path(s.arms, s.obstacles, r.path).collision_free);
}

// Options whose search is bounded by a count, not the clock (no test depends
// on the machine's speed): a solvable scene is solved long before the count.
GlobalPlannerOptions counted() {
  GlobalPlannerOptions o;
  o.max_iterations = 200000;
  return o;
}

TEST(GlobalPlanner, SolvesTheDeadlockScene) {
  const test::PlanningScene s = test::deadlock_scene();
  ASSERT_EQ(plan(s.arms, s.obstacles, s.start, s.goal).status, PlanStatus::Deadlock);
  const auto goals = goal_configurations(s.arms, s.obstacles, s.start, s.goal).configurations;
  ASSERT_FALSE(goals.empty());
  const GlobalPlanResult r = plan_global(s.arms, s.obstacles, s.start, goals, counted());
  expect_sound(s, goals, r);
}

TEST(GlobalPlanner, EveryAlgorithmGivesACheckedPath) {
  const test::PlanningScene s = test::easy_scene();
  const auto goals = goal_configurations(s.arms, s.obstacles, s.start, s.goal).configurations;
  ASSERT_FALSE(goals.empty());
  for (GlobalAlgorithm a : {GlobalAlgorithm::RRTConnect, GlobalAlgorithm::PRM, GlobalAlgorithm::KPIECE1,
                            GlobalAlgorithm::BiTRRT, GlobalAlgorithm::RRT, GlobalAlgorithm::VarmRRTConnect}) {
    SCOPED_TRACE(to_string(a));
    GlobalPlannerOptions o = counted();  // each stops at its first solution
    o.algorithm = a;
    expect_sound(s, goals, plan_global(s.arms, s.obstacles, s.start, goals, o));
    EXPECT_EQ(parse_global_algorithm(to_string(a), "x"), a);
  }
}

TEST(GlobalPlanner, UnshortenedPathsPassTheCheckToo) {
  const test::PlanningScene s = test::deadlock_scene();
  const auto goals = goal_configurations(s.arms, s.obstacles, s.start, s.goal).configurations;
  for (GlobalAlgorithm a : {GlobalAlgorithm::RRTConnect, GlobalAlgorithm::VarmRRTConnect}) {
    SCOPED_TRACE(to_string(a));
    GlobalPlannerOptions o = counted();
    o.algorithm = a;
    o.simplify = false;
    const GlobalPlanResult r = plan_global(s.arms, s.obstacles, s.start, goals, o);
    expect_sound(s, goals, r);
    EXPECT_EQ(r.simplify_ms, 0.0);
    // Shortened: never longer.
    o.simplify = true;
    const GlobalPlanResult shorter = plan_global(s.arms, s.obstacles, s.start, goals, o);
    expect_sound(s, goals, shorter);
    EXPECT_EQ(shorter.goal_index, r.goal_index);
    EXPECT_LE(joint_path_length(shorter.path), joint_path_length(r.path) + 1e-9);
  }
}

// Without `certify` (the hybrid, which checks what it makes of the path)
// the same path comes back unchecked: no final check ran, and the path
// passes it all the same.
TEST(GlobalPlanner, WithoutCertifyTheSamePathComesBackUnchecked) {
  const test::PlanningScene s = test::deadlock_scene();
  const auto goals = goal_configurations(s.arms, s.obstacles, s.start, s.goal).configurations;
  for (GlobalAlgorithm a : {GlobalAlgorithm::RRTConnect, GlobalAlgorithm::VarmRRTConnect}) {
    SCOPED_TRACE(to_string(a));
    GlobalPlannerOptions o = counted();
    o.algorithm = a;
    const GlobalPlanResult checked = plan_global(s.arms, s.obstacles, s.start, goals, o);
    expect_sound(s, goals, checked);
    EXPECT_GT(checked.check.checks, 0);
    o.certify = false;
    const GlobalPlanResult r = plan_global(s.arms, s.obstacles, s.start, goals, o);
    expect_sound(s, goals, r);
    EXPECT_EQ(r.check.checks, 0);
    EXPECT_EQ(r.path, checked.path);
  }
}

TEST(GlobalPlanner, FailuresAreStatuses) {
  const test::PlanningScene s = test::easy_scene();
  const auto goals = goal_configurations(s.arms, s.obstacles, s.start, s.goal).configurations;
  for (GlobalAlgorithm a : {GlobalAlgorithm::RRTConnect, GlobalAlgorithm::VarmRRTConnect}) {
    SCOPED_TRACE(to_string(a));
    GlobalPlannerOptions o;
    o.algorithm = a;
    EXPECT_EQ(plan_global(s.arms, s.obstacles, s.start, {}, o).status, GlobalStatus::NoGoal);
    const Obstacles on_start({Obstacle::circle({0.2, 0.05}, 0.1)});
    EXPECT_EQ(plan_global(s.arms, on_start, s.start, goals, o).status, GlobalStatus::StartInCollision);
    // Every goal configuration in collision.
    const Obstacles on_goals({Obstacle::circle({0.3, 1.4}, 0.3)});
    EXPECT_EQ(plan_global(s.arms, on_goals, s.start, goals, o).status, GlobalStatus::NoGoal);
  }
}

// issue 18 item 7: OMPL searches the periodic joints in [-pi, pi]: a start
// 1e6 rad out (2 pi k) no longer makes it travel 1e6 rad; the path begins
// exactly at the start and stays in its period.
TEST(GlobalPlanner, APeriodicJointFarOutIsWrapped) {
  test::PlanningScene s = test::deadlock_scene();
  const auto goals = goal_configurations(s.arms, s.obstacles, s.start, s.goal).configurations;
  ASSERT_FALSE(goals.empty());
  const double shift = 2 * EIGEN_PI * 159155;
  s.start[0] += shift;
  for (GlobalAlgorithm a : {GlobalAlgorithm::RRTConnect, GlobalAlgorithm::VarmRRTConnect}) {
    SCOPED_TRACE(to_string(a));
    GlobalPlannerOptions o = counted();
    o.algorithm = a;
    const GlobalPlanResult r = plan_global(s.arms, s.obstacles, s.start, goals, o);
    ASSERT_TRUE(r.solved()) << to_string(r.status);
    EXPECT_EQ(r.path.front(), s.start);
    EXPECT_TRUE(check_path(s.arms, s.obstacles, r.path).collision_free);
    EXPECT_LE(std::abs(r.path.back()[0] - shift - goals[static_cast<size_t>(r.goal_index)][0]), 1e-6);
    EXPECT_LE(joint_path_length(r.path), 100.0);
  }
}

// issue 26 item 6: a periodic joint's goal at -3 rad from a start at 3 rad is
// 0.28 rad away (through pi), not 6: the path takes the short way.
TEST(GlobalPlanner, APeriodicJointTakesTheShortWayToItsGoal) {
  const test::PlanningScene s0 = test::easy_scene();
  test::PlanningScene s = s0;
  s.obstacles = Obstacles();
  s.start << 3.0, 0.3, 0.3, 0.3, 0.3;
  Eigen::VectorXd goal = s.start;
  goal[0] = -3.0;
  goal[1] = 0.5;
  for (GlobalAlgorithm a : {GlobalAlgorithm::RRTConnect, GlobalAlgorithm::VarmRRTConnect}) {
    SCOPED_TRACE(to_string(a));
    GlobalPlannerOptions o;
    o.algorithm = a;
    const GlobalPlanResult r = plan_global(s.arms, s.obstacles, s.start, {goal}, o, 1, Deadline::in(20.0));
    expect_sound(s, {goal}, r);
    EXPECT_LT(joint_path_lengths(r.path)[0], 1.0);  // 0.28 straight; the long way is 6
    EXPECT_NEAR(r.path.back()[0], -3.0 + 2 * EIGEN_PI, 1e-12);
  }
}

// issue 18 item 6: OMPL is seeded per call: the same seed gives the same
// path after calls with other seeds (its generators were seeded once per
// process before), and other seeds other paths.
TEST(GlobalPlanner, TheSameSeedGivesTheSamePathInAnyOrder) {
  const test::PlanningScene s = test::deadlock_scene();
  const auto goals = goal_configurations(s.arms, s.obstacles, s.start, s.goal).configurations;
  GlobalPlannerOptions o = counted();
  // RRT is seeded the same way, but takes seconds on this scene.
  for (GlobalAlgorithm a : {GlobalAlgorithm::RRTConnect, GlobalAlgorithm::BiTRRT, GlobalAlgorithm::VarmRRTConnect}) {
    SCOPED_TRACE(to_string(a));
    o.algorithm = a;
    const GlobalPlanResult r1 = plan_global(s.arms, s.obstacles, s.start, goals, o, 1);
    const GlobalPlanResult r2 = plan_global(s.arms, s.obstacles, s.start, goals, o, 2);
    const GlobalPlanResult r3 = plan_global(s.arms, s.obstacles, s.start, goals, o, 1);
    ASSERT_TRUE(r1.solved() && r2.solved() && r3.solved());
    EXPECT_FALSE(r1.time_limited || r3.time_limited);
    EXPECT_EQ(r1.path, r3.path);
    EXPECT_NE(r1.path, r2.path);
  }
}

// issue 18 item 5: a limit beyond what int64 nanoseconds hold is no limit
// (it was a millisecond); a tiny one ends the run at once and says so.
TEST(GlobalPlanner, HugeAndTinyTimeLimits) {
  const test::PlanningScene s = test::deadlock_scene();
  const auto goals = goal_configurations(s.arms, s.obstacles, s.start, s.goal).configurations;
  for (GlobalAlgorithm a : {GlobalAlgorithm::RRTConnect, GlobalAlgorithm::VarmRRTConnect}) {
    SCOPED_TRACE(to_string(a));
    GlobalPlannerOptions o;
    o.algorithm = a;
    expect_sound(s, goals, plan_global(s.arms, s.obstacles, s.start, goals, o, 1, Deadline::in(1e12)));
    const GlobalPlanResult r = plan_global(s.arms, s.obstacles, s.start, goals, o, 1, Deadline::in(1e-6));
    EXPECT_FALSE(r.solved());
    EXPECT_EQ(r.status, GlobalStatus::Timeout);
    EXPECT_TRUE(r.time_limited);
  }
}

// issue 18 item 5: one motion across 1e6 rad (a joint with wide limits and
// OMPL's default range) took 16.7 s to check; the motion validator stops at
// the deadline (PathCheckOptions::deadline in check_piece).
TEST(GlobalPlanner, EndsWithinItsTimeLimitOnAMotionOfAMillionRadians) {
  std::vector<JointLimits> limits(5, JointLimits{-EIGEN_PI, EIGEN_PI});
  limits[0] = {-1e6, 1e6};
  const VirtualArms arms(make_planar_chain(std::vector<PlanarLink>(5, {0.4, 1.0, 0.2, 0.01}), {0, 0}, limits),
                         test::paper_points(), Task::planar_xy());
  const Obstacles obstacles({Obstacle::segment({1.45, 0.2}, {1.45, 1.6})});
  Eigen::VectorXd start(5), goal(5);
  // The deadlock scene's start, 9e5 rad below and above (2 pi k).
  start << 1.6 - 2 * EIGEN_PI * 143239, -0.5, -0.5, -0.5, -0.5;
  goal << 1.6 + 2 * EIGEN_PI * 143239, -0.5, -0.5, -0.5, -0.5;
  for (GlobalAlgorithm a : {GlobalAlgorithm::RRTConnect, GlobalAlgorithm::VarmRRTConnect}) {
    GlobalPlannerOptions o;
    o.algorithm = a;
    o.range = 0;  // OMPL's default: 0.2 of the extent, 4e5 rad
    // The deadline ends it (a hang would be the ctest timeout, not a wall-clock assertion).
    const GlobalPlanResult r = plan_global(arms, obstacles, start, {goal}, o, 1, Deadline::in(1.0));
    if (r.solved()) {
      EXPECT_TRUE(check_path(arms, obstacles, r.path).collision_free);
    }
  }
}

// max_iterations: a count, not the clock, ends a search that cannot succeed
// (the first link of a two-link arm cannot turn past the circles above and
// below its base: no path joins the start, pointing right, to a goal pointing left).
TEST(GlobalPlanner, ACountEndsASearchThatFindsNothing) {
  const VirtualArms arms(make_planar_chain(std::vector<PlanarLink>(2, {0.5, 1.0, 0.25, 0.01}), {0, 0}), {},
                         Task::planar_xy());
  const Obstacles blocked({Obstacle::circle({0, 0.3}, 0.2), Obstacle::circle({0, -0.3}, 0.2)});
  Eigen::VectorXd start = Eigen::VectorXd::Zero(2), goal(2);
  goal << EIGEN_PI, 0.3;
  for (GlobalAlgorithm a : {GlobalAlgorithm::RRTConnect, GlobalAlgorithm::VarmRRTConnect}) {
    SCOPED_TRACE(to_string(a));
    GlobalPlannerOptions o = counted();
    o.algorithm = a;
    o.max_iterations = 2000;
    const GlobalPlanResult r = plan_global(arms, blocked, start, {goal}, o);
    EXPECT_FALSE(r.solved());
    EXPECT_EQ(r.status, GlobalStatus::Timeout);
    o.max_iterations = -1;
    EXPECT_THROW(plan_global(arms, blocked, start, {goal}, o), InputError);
  }
}

TEST(GlobalPlanner, BadInputNamesTheField) {
  const test::PlanningScene s = test::easy_scene();
  GlobalPlannerOptions o;
  o.range = -1;
  try {
    plan_global(s.arms, s.obstacles, s.start, {s.start}, o);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "global.range");
  }
  EXPECT_THROW(plan_global(s.arms, s.obstacles, s.start, {Eigen::VectorXd::Zero(2)}), InputError);
  EXPECT_THROW(parse_global_algorithm("astar", "--global-planner"), InputError);
  EXPECT_EQ(parse_global_algorithm("varm_rrt_connect", "x"), GlobalAlgorithm::VarmRRTConnect);
  o = GlobalPlannerOptions();
  o.shortcut_stall_attempts = 0;
  EXPECT_THROW(plan_global(s.arms, s.obstacles, s.start, {s.start}, o), InputError);
}

}  // namespace
}  // namespace varm
