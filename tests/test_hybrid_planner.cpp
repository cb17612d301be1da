// The hybrid planner: on a scene the local planner solves, its result is the
// local planner's (no global phase); on the scene where it deadlocks, the
// hybrid reaches the goal; every reported success passes the final check.

#include "varm/hybrid_planner.hpp"

#include <gtest/gtest.h>

#include "support/planning_scenes.hpp"
#include "varm/error.hpp"
#include "varm/kinematics.hpp"

namespace varm {
namespace {

void expect_reached(const test::PlanningScene& s, const HybridResult& r, const HybridOptions& o) {
  ASSERT_TRUE(r.plan.reached) << to_string(r.status);
  EXPECT_EQ(r.plan.status, PlanStatus::Reached);
  EXPECT_EQ(r.plan.path.front(), s.start);
  EXPECT_EQ(r.plan.steps + 1, static_cast<int>(r.plan.path.size()));
  PathCheckOptions c;
  c.resolution = o.local.check_resolution;
  EXPECT_TRUE(check_path(s.arms, s.obstacles, r.plan.path, c).collision_free);
  KinematicsData d(s.arms);
  compute_positions(s.arms, r.plan.path.back(), d);
  EXPECT_LE((d.points.col(s.arms.num_points() - 1).head<2>() - s.goal).norm(), o.local.goal_tolerance);
  EXPECT_LE(r.plan.end_error, o.local.goal_tolerance);
}

TEST(HybridPlanner, KeepsTheLocalResultWhenItReachesAndShorteningIsOff) {
  const test::PlanningScene s = test::easy_scene();
  const PlanResult local = plan(s.arms, s.obstacles, s.start, s.goal);
  ASSERT_TRUE(local.reached);
  HybridOptions o;
  o.shorten = false;
  const HybridResult r = plan_hybrid(s.arms, s.obstacles, s.start, s.goal, o);
  EXPECT_EQ(r.status, HybridStatus::ReachedLocal);
  EXPECT_FALSE(r.used_global);
  ASSERT_EQ(r.phases.size(), 1u);
  EXPECT_EQ(r.phases[0].name, "local");
  EXPECT_EQ(r.plan.path, local.path);
  expect_reached(s, r, o);
}

TEST(HybridPlanner, ShortensTheLocalResultWhenItReaches) {
  const test::PlanningScene s = test::easy_scene();
  const PlanResult local = plan(s.arms, s.obstacles, s.start, s.goal);
  ASSERT_TRUE(local.reached);
  const HybridOptions o;
  const HybridResult r = plan_hybrid(s.arms, s.obstacles, s.start, s.goal, o);
  EXPECT_EQ(r.status, HybridStatus::ReachedLocal);
  EXPECT_FALSE(r.used_global);
  ASSERT_EQ(r.phases.size(), 2u);
  EXPECT_EQ(r.phases[1].name, "shorten");
  EXPECT_EQ(r.plan.path.back(), local.path.back());
  EXPECT_LE(shortening_objective(s.arms, r.plan.path, o.shortening),
            shortening_objective(s.arms, local.path, o.shortening));
  EXPECT_EQ(r.plan.check.collision_free, true);
  expect_reached(s, r, o);
}

TEST(HybridPlanner, SolvesTheSceneWhereTheLocalPlannerDeadlocks) {
  const test::PlanningScene s = test::deadlock_scene();
  ASSERT_EQ(plan(s.arms, s.obstacles, s.start, s.goal).status, PlanStatus::Deadlock);
  HybridOptions o;
  o.time_limit = 5.0;
  const HybridResult r = plan_hybrid(s.arms, s.obstacles, s.start, s.goal, o);
  EXPECT_EQ(r.status, HybridStatus::ReachedGlobal);
  EXPECT_TRUE(r.used_global);
  EXPECT_GT(r.goal_configurations, 0);
  ASSERT_GE(r.phases.size(), 3u);
  EXPECT_EQ(r.phases[0].name, "local");
  EXPECT_EQ(r.phases[0].status, "deadlock");
  EXPECT_EQ(r.phases.back().name, "shorten");  // the whole path, local finish included
  expect_reached(s, r, o);
}

TEST(HybridPlanner, GlobalAloneReachesToo) {
  const test::PlanningScene s = test::deadlock_scene();
  HybridOptions o;
  o.local_first = false;
  o.time_limit = 5.0;
  const HybridResult r = plan_hybrid(s.arms, s.obstacles, s.start, s.goal, o);
  EXPECT_EQ(r.status, HybridStatus::ReachedGlobal);
  EXPECT_EQ(r.phases.front().name, "goal_configurations");
  expect_reached(s, r, o);
}

TEST(HybridPlanner, UnreachableGoalIsAStatus) {
  const test::PlanningScene s = test::easy_scene();
  HybridOptions o;
  o.goals.max_seeds = 5;
  const HybridResult r = plan_hybrid(s.arms, s.obstacles, s.start, {5.0, 0.0}, o);
  EXPECT_EQ(r.status, HybridStatus::NoGoalConfiguration);
  EXPECT_FALSE(r.plan.reached);
}

TEST(HybridPlanner, BadTimeLimitNamesTheField) {
  const test::PlanningScene s = test::easy_scene();
  HybridOptions o;
  o.time_limit = -1;
  try {
    plan_hybrid(s.arms, s.obstacles, s.start, s.goal, o);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "time_limit");
  }
}

}  // namespace
}  // namespace varm
