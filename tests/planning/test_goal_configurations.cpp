// Goal configurations: every one puts the end-point at the goal, is
// collision-free with the asked clearance, respects the limits and differs
// from the others; none for an unreachable goal; bad options name the field.

#include "varm/planning/goal_configurations.hpp"

#include <chrono>

#include <gtest/gtest.h>

#include "support/planning_scenes.hpp"
#include "varm/error.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm {
namespace {

void expect_valid(const test::PlanningScene& s, const GoalConfigurations& g, const GoalConfigurationOptions& o) {
  KinematicsData d(s.arms);
  for (size_t i = 0; i < g.configurations.size(); ++i) {
    const Eigen::VectorXd& q = g.configurations[i];
    compute_positions(s.arms, q, d);
    EXPECT_LE((d.points.col(s.arms.num_points() - 1).head<2>() - s.goal).norm(), o.tolerance);
    EXPECT_GT(clearance(s.arms, s.obstacles, d, o.collision), o.min_clearance);
    for (int k = 0; k < s.arms.dof(); ++k) {
      const auto& lim = s.arms.chain().link(k).limits;
      if (lim) {
        EXPECT_GE(q[k], lim->lower);
        EXPECT_LE(q[k], lim->upper);
      }
    }
    for (size_t j = 0; j < i; ++j)
      EXPECT_GT((g.configurations[j] - q).cwiseAbs().maxCoeff(), o.min_separation);
  }
}

TEST(GoalConfigurations, ReachTheGoalCollisionFreeAndDistinct) {
  const test::PlanningScene s = test::deadlock_scene();
  GoalConfigurationOptions o;
  o.count = 5;
  const GoalConfigurations g = goal_configurations(s.arms, s.obstacles, s.start, s.goal, o);
  ASSERT_FALSE(g.configurations.empty());
  EXPECT_LE(static_cast<int>(g.configurations.size()), o.count);
  EXPECT_LE(g.seeds_tried, o.max_seeds + 1);
  expect_valid(s, g, o);
}

TEST(GoalConfigurations, RespectJointLimits) {
  test::PlanningScene s = test::easy_scene();
  std::vector<JointLimits> limits(5, {-1.0, 1.0});
  s.arms = VirtualArms(make_planar_chain(std::vector<PlanarLink>(5, {0.4, 0, 0, 0}), {0, 0}, limits), {},
                       Task::planar_xy());
  GoalConfigurationOptions o;
  o.count = 4;
  const GoalConfigurations g = goal_configurations(s.arms, s.obstacles, s.start, s.goal, o);
  EXPECT_FALSE(g.configurations.empty());
  expect_valid(s, g, o);
}

TEST(GoalConfigurations, NoneForAGoalOutOfReach) {
  const test::PlanningScene s = test::easy_scene();
  GoalConfigurationOptions o;
  o.max_seeds = 10;
  const GoalConfigurations g = goal_configurations(s.arms, s.obstacles, s.start, {3.0, 0.0}, o);
  EXPECT_TRUE(g.configurations.empty());
  EXPECT_EQ(g.converged, 0);
}

TEST(GoalConfigurations, ExtraSeedsComeFirst) {
  const test::PlanningScene s = test::easy_scene();
  // A seed that already solves the problem is kept as the first configuration.
  GoalConfigurationOptions o;
  o.count = 1;
  const GoalConfigurations first = goal_configurations(s.arms, s.obstacles, s.start, s.goal, o);
  ASSERT_EQ(first.configurations.size(), 1u);
  o.extra_seeds = {first.configurations[0]};
  o.seed = 99;
  const GoalConfigurations again = goal_configurations(s.arms, s.obstacles, s.start, s.goal, o);
  ASSERT_EQ(again.configurations.size(), 1u);
  EXPECT_EQ(again.seeds_tried, 1);
  EXPECT_LT((again.configurations[0] - first.configurations[0]).norm(), 1e-9);
}

// issue 18 item 7: angles of joints without limits are periodic; a start
// shifted by 2 pi k gives the same configurations, all in [-pi, pi].
TEST(GoalConfigurations, AShiftedStartGivesTheSameConfigurations) {
  const test::PlanningScene s = test::deadlock_scene();
  Eigen::VectorXd shifted = s.start;
  shifted[0] += 2 * EIGEN_PI * 159155;
  shifted[2] -= 2 * EIGEN_PI * 3;
  const Eigen::VectorXd w = wrap_angles(s.arms.chain(), shifted);
  EXPECT_LE((w - s.start).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LE(w.cwiseAbs().maxCoeff(), EIGEN_PI);
  const GoalConfigurationOptions o;
  const GoalConfigurations a = goal_configurations(s.arms, s.obstacles, s.start, s.goal, o);
  const GoalConfigurations b = goal_configurations(s.arms, s.obstacles, shifted, s.goal, o);
  ASSERT_FALSE(a.configurations.empty());
  ASSERT_EQ(a.configurations.size(), b.configurations.size());
  for (size_t i = 0; i < a.configurations.size(); ++i) {
    EXPECT_LE((a.configurations[i] - b.configurations[i]).cwiseAbs().maxCoeff(), 1e-6) << i;
    EXPECT_LE(b.configurations[i].cwiseAbs().maxCoeff(), EIGEN_PI);
  }
}

TEST(GoalConfigurations, ADeadlineInThePastEndsTheSearchAndSaysSo) {
  const test::PlanningScene s = test::deadlock_scene();
  GoalConfigurationOptions o;
  o.deadline = std::chrono::steady_clock::now();
  const GoalConfigurations g = goal_configurations(s.arms, s.obstacles, s.start, s.goal, o);
  EXPECT_TRUE(g.time_limited);
  EXPECT_TRUE(g.configurations.empty());
  EXPECT_FALSE(goal_configurations(s.arms, s.obstacles, s.start, s.goal).time_limited);
}

TEST(GoalConfigurations, BadOptionsNameTheField) {
  const test::PlanningScene s = test::easy_scene();
  GoalConfigurationOptions o;
  o.tolerance = -1;
  try {
    goal_configurations(s.arms, s.obstacles, s.start, s.goal, o);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "goals.tolerance");
  }
  EXPECT_THROW(goal_configurations(s.arms, s.obstacles, Eigen::VectorXd::Zero(3), s.goal), InputError);
}

}  // namespace
}  // namespace varm
