// The null-space baseline (Maciejewski and Klein, 1985): the avoidance part of
// a step leaves the end-point's task motion as it is and moves the nearest
// point away; the planner reaches goals in open space; every reported
// success passes the final path check.

#include "varm/planning/null_space_planner.hpp"
#include "varm/planning/planar.hpp"

#include <random>

#include <gtest/gtest.h>

#include "support/planning_scenes.hpp"
#include "support/sample_arms.hpp"
#include "varm/error.hpp"

namespace varm {
namespace {

TEST(NullSpacePlanner, StepKeepsTheEndPointTaskMotion) {
  const VirtualArms arms(test::paper_arm(), test::paper_points(), Task::planar_xy());
  std::mt19937 rng(7);
  KinematicsData d(arms);
  NullSpaceOptions o;
  NullSpaceOptions off = o;
  off.activation_distance = 1e-9;  // nothing is near enough: the primary task alone
  int active = 0;
  for (int trial = 0; trial < 200 && active < 20; ++trial) {
    const Eigen::VectorXd q = test::random_q(rng, 5, 1.2);
    compute_kinematics(arms, q, d);
    // An obstacle just beside the middle of link 3.
    const Eigen::Vector2d mid = 0.5 * (d.joint_positions.col(2) + d.joint_positions.col(3)).head<2>();
    const Eigen::Vector2d dir = (d.joint_positions.col(3) - d.joint_positions.col(2)).head<2>().normalized();
    const Obstacles obstacles({Obstacle::circle(mid + 0.08 * Eigen::Vector2d(-dir.y(), dir.x()), 0.03)});
    const Clearance c = arm_clearance(arms, obstacles, d, {0.0, false});
    if (!(c.distance > 0 && c.distance < o.activation_distance) || c.obstacle != 0) continue;
    ++active;
    const Eigen::Vector2d goal(1.0, 1.0);
    const Eigen::VectorXd with = null_space_step(arms, d, c, goal, o);
    const Eigen::VectorXd without = null_space_step(arms, d, c, goal, off);
    const Eigen::MatrixXd je = d.jacobian.bottomRows(2);
    // The end-point's first-order motion is the primary task's, with or without avoidance.
    EXPECT_LT((je * with - je * without).norm(), 1e-9 * (1 + without.norm()));
    const Eigen::Vector2d dxe = (goal - d.points.col(arms.num_points() - 1).head<2>()) .normalized() * o.step;
    EXPECT_LT((je * without - dxe).norm(), 1e-9);
    // The avoidance part brings the nearest point's motion closer to its
    // desired push away (a least-squares solution in the null space).
    Eigen::MatrixXd jo = Eigen::MatrixXd::Zero(2, 5);
    for (int j = 0; j <= c.link; ++j) {
      const Eigen::Vector2d r = c.on_link - d.joint_positions.col(j).head<2>();
      jo(0, j) = -r.y();
      jo(1, j) = r.x();
    }
    const Eigen::Vector2d away = (c.on_link - c.on_other).normalized();
    const Eigen::Vector2d dxo = away * o.gain * o.step * (o.activation_distance - c.distance) / o.activation_distance;
    EXPECT_LE((jo * with - dxo).norm(), (jo * without - dxo).norm() + 1e-12);
  }
  EXPECT_GE(active, 10);
}

TEST(NullSpacePlanner, ReachesAGoalInOpenSpace) {
  test::PlanningScene s = test::easy_scene();
  s.obstacles = Obstacles({Obstacle::circle({-1.0, -1.0}, 0.1)});
  const PlanResult r = plan_null_space(s.arms, s.obstacles, s.start, s.goal);
  ASSERT_TRUE(r.reached()) << to_string(r.status);
  EXPECT_LE(r.end_error, NullSpaceOptions{}.goal_tolerance);
  EXPECT_EQ(r.path.front(), s.start);
  EXPECT_EQ(static_cast<int>(r.path.size()), r.steps + 1);
  EXPECT_TRUE(check_path(s.arms, s.obstacles, r.path).collision_free);
}

TEST(NullSpacePlanner, EveryReportedSuccessPassesTheCheck) {
  for (const test::PlanningScene& s : {test::easy_scene(), test::deadlock_scene()}) {
    const PlanResult r = plan_null_space(s.arms, s.obstacles, s.start, s.goal);
    EXPECT_EQ(r.reached(), r.status == PlanStatus::Reached);
    if (r.reached()) {
      EXPECT_TRUE(check_path(s.arms, s.obstacles, r.path).collision_free);
    }
    EXPECT_NE(r.status, PlanStatus::PathInCollision);
  }
  // Where the goal is straight behind a wall, it cannot reach it.
  const test::PlanningScene s = test::deadlock_scene();
  EXPECT_FALSE(plan_null_space(s.arms, s.obstacles, s.start, s.goal).reached());
}

TEST(NullSpacePlanner, StartInCollisionAndBadOptions) {
  const test::PlanningScene s = test::easy_scene();
  const Obstacles on_start({Obstacle::circle({0.2, 0.05}, 0.1)});
  EXPECT_EQ(plan_null_space(s.arms, on_start, s.start, s.goal).status, PlanStatus::StartInCollision);
  NullSpaceOptions o;
  o.gain = 0;
  try {
    plan_null_space(s.arms, s.obstacles, s.start, s.goal, o);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "null_space.gain");
  }
  EXPECT_EQ(null_space_options(PlannerOptions{}).activation_distance, PlannerOptions{}.search_radius);
}

TEST(NullSpacePlanner, NearASingularityEveryStepIsBoundedAndTheTimeLimitHolds) {
  // Issue 12's arm nearly straight: Je^+ gives a huge dq there.
  const VirtualArms arms(test::planar_arm(3, 0.4), {}, Task::planar_xy());
  const Obstacles obs({Obstacle::circle({0.6, 0.6}, 0.1)});
  NullSpaceOptions o;
  for (const double bend : {1e-4, 1e-6, 1e-8, 1e-10}) {
    const PlanResult r =
        plan_null_space(arms, obs, Eigen::Vector3d(0.0, bend, 0.0), Eigen::Vector2d(1.1, 0.0), o, Deadline::in(5.0));
    SCOPED_TRACE(::testing::Message() << "bend " << bend << ": " << to_string(r.status));
    for (size_t w = 0; w + 1 < r.path.size(); ++w)
      ASSERT_LE((r.path[w + 1] - r.path[w]).cwiseAbs().maxCoeff(), o.max_joint_step * (1 + 1e-12));
    EXPECT_LE(r.steps, o.max_steps);
    if (r.reached()) {
      EXPECT_TRUE(check_path(arms, obs, r.path).collision_free);
    }
  }
  // A limit that is over before the first step.
  const test::PlanningScene s = test::easy_scene();
  const PlanResult r = plan_null_space(s.arms, s.obstacles, s.start, s.goal, o, Deadline::in(1e-9));
  EXPECT_EQ(r.status, PlanStatus::TimeLimit);
  EXPECT_FALSE(r.reached());
  EXPECT_EQ(r.steps, 0);
  // The planner's options carry it over.
  PlannerOptions p;
  p.max_joint_step = 0.1;
  EXPECT_EQ(null_space_options(p).max_joint_step, 0.1);
  o.max_joint_step = -1;
  EXPECT_THROW(plan_null_space(s.arms, s.obstacles, s.start, s.goal, o), InputError);
}

}  // namespace
}  // namespace varm
