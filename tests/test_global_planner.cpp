// The OMPL joint-space planner with varm's collision checking: every path it
// reports passes the final whole-path check, starts at the start and ends on
// a goal configuration; it solves the scene where the local planner
// deadlocks; its failures are statuses.

#include "varm/global_planner.hpp"

#include <gtest/gtest.h>

#include "support/planning_scenes.hpp"
#include "varm/error.hpp"
#include "varm/goal_configurations.hpp"
#include "varm/planner.hpp"

namespace varm {
namespace {

void expect_sound(const test::PlanningScene& s, const std::vector<Eigen::VectorXd>& goals,
                  const GlobalPlanResult& r) {
  ASSERT_TRUE(r.solved) << to_string(r.status);
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_EQ(r.path.front(), s.start);
  ASSERT_GE(r.goal_index, 0);
  EXPECT_EQ(r.path.back(), goals[static_cast<size_t>(r.goal_index)]);
  EXPECT_TRUE(check_path(s.arms, s.obstacles, r.path).collision_free);
}

TEST(GlobalPlanner, SolvesTheDeadlockScene) {
  const test::PlanningScene s = test::deadlock_scene();
  ASSERT_EQ(plan(s.arms, s.obstacles, s.start, s.goal).status, PlanStatus::Deadlock);
  const auto goals = goal_configurations(s.arms, s.obstacles, s.start, s.goal).configurations;
  ASSERT_FALSE(goals.empty());
  GlobalPlannerOptions o;
  o.time_limit = 5.0;
  const GlobalPlanResult r = plan_global(s.arms, s.obstacles, s.start, goals, o);
  expect_sound(s, goals, r);
}

TEST(GlobalPlanner, EveryAlgorithmGivesACheckedPath) {
  const test::PlanningScene s = test::easy_scene();
  const auto goals = goal_configurations(s.arms, s.obstacles, s.start, s.goal).configurations;
  ASSERT_FALSE(goals.empty());
  for (GlobalAlgorithm a : {GlobalAlgorithm::RRTConnect, GlobalAlgorithm::PRM, GlobalAlgorithm::KPIECE1,
                            GlobalAlgorithm::BiTRRT, GlobalAlgorithm::RRT}) {
    SCOPED_TRACE(to_string(a));
    GlobalPlannerOptions o;
    o.algorithm = a;
    // A bound, not a target: each stops at its first solution (about 0.6 s
    // under ASan), but a loaded machine under ASan has needed more than 3 s.
    o.time_limit = 20.0;
    expect_sound(s, goals, plan_global(s.arms, s.obstacles, s.start, goals, o));
    EXPECT_EQ(parse_global_algorithm(to_string(a), "x"), a);
  }
}

TEST(GlobalPlanner, UnshortenedPathsPassTheCheckToo) {
  const test::PlanningScene s = test::deadlock_scene();
  const auto goals = goal_configurations(s.arms, s.obstacles, s.start, s.goal).configurations;
  GlobalPlannerOptions o;
  o.time_limit = 5.0;
  o.simplify = false;
  const GlobalPlanResult r = plan_global(s.arms, s.obstacles, s.start, goals, o);
  expect_sound(s, goals, r);
  EXPECT_EQ(r.simplify_ms, 0.0);
}

TEST(GlobalPlanner, FailuresAreStatuses) {
  const test::PlanningScene s = test::easy_scene();
  const auto goals = goal_configurations(s.arms, s.obstacles, s.start, s.goal).configurations;
  EXPECT_EQ(plan_global(s.arms, s.obstacles, s.start, {}).status, GlobalStatus::NoGoal);
  const Obstacles on_start({Obstacle::circle({0.2, 0.05}, 0.1)});
  EXPECT_EQ(plan_global(s.arms, on_start, s.start, goals).status, GlobalStatus::StartInCollision);
}

TEST(GlobalPlanner, BadInputNamesTheField) {
  const test::PlanningScene s = test::easy_scene();
  GlobalPlannerOptions o;
  o.time_limit = 0;
  try {
    plan_global(s.arms, s.obstacles, s.start, {s.start}, o);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "global.time_limit");
  }
  EXPECT_THROW(plan_global(s.arms, s.obstacles, s.start, {Eigen::VectorXd::Zero(2)}), InputError);
  EXPECT_THROW(parse_global_algorithm("astar", "--global-planner"), InputError);
}

}  // namespace
}  // namespace varm
