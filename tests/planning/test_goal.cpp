#include "varm/planning/goal.hpp"
#include "varm/planning/planar.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "varm/error.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "../support/sample_arms.hpp"

namespace varm::test {
namespace {
VirtualArms spatial_arms(int) { return VirtualArms(panda_chain(), panda_points(), Task::spatial_xyz()); }
}  // namespace
}  // namespace varm::test

namespace varm {
namespace {

TEST(Goal, JointTargetIsMetAtItsOwnConfigurationAndErrorsAreZero) {
  const VirtualArms arms = test::spatial_arms(7);
  std::mt19937 rng(3);
  Eigen::VectorXd q = test::panda_random_q(rng);
  const Goal goal = Goal::joints(q, 1e-3);
  validate(goal, arms);
  const GoalError e = goal_error(arms, goal[0], q, 0.005);
  EXPECT_TRUE(e.met);
  EXPECT_NEAR(e.joint_error, 0.0, 1e-15);
  EXPECT_NEAR(e.end_error, 0.0, 1e-12);
  EXPECT_NEAR(e.orientation_error, 0.0, 1e-7);
  q[2] += 2e-3;
  const GoalError off = goal_error(arms, goal[0], q, 0.005);
  EXPECT_FALSE(off.met);
  EXPECT_NEAR(off.joint_error, 2e-3, 1e-12);
}

TEST(Goal, PoseTargetAtTheTipFrameIsMetAndATurnIsMeasured) {
  const VirtualArms arms = test::spatial_arms(7);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(arms.dof(), 0.3);
  KinematicsData kin(arms);
  compute_positions(arms, q, kin);
  const Goal goal = Goal::pose(kin.tip.translation(), kin.tip.linear(), 1e-3, 1e-2);
  validate(goal, arms);
  EXPECT_TRUE(goal_error(arms, goal[0], q, 0.005).met);
  // The same position, the orientation turned by 0.05 rad about some axis.
  const Eigen::Matrix3d turned = Eigen::AngleAxisd(0.05, Eigen::Vector3d(1, 2, 3).normalized()) * kin.tip.linear();
  const Goal other = Goal::pose(kin.tip.translation(), turned, 1e-3, 1e-2);
  const GoalError e = goal_error(arms, other[0], q, 0.005);
  EXPECT_FALSE(e.met);
  EXPECT_NEAR(e.orientation_error, 0.05, 1e-9);
  EXPECT_NEAR(e.end_error, 0.0, 1e-12);
}

TEST(Goal, AnyOfSeveralIsEnoughAndTheIndexNamesIt) {
  const VirtualArms arms = test::spatial_arms(7);
  std::mt19937 rng(5);
  const Eigen::VectorXd q = test::panda_random_q(rng);
  KinematicsData kin(arms);
  compute_positions(arms, q, kin);
  GoalTarget far;
  far.position = kin.tip.translation() + Eigen::Vector3d(0.3, 0, 0);
  GoalTarget here;
  here.kind = GoalKind::Joints;
  here.joints = q;
  const Goal goal({far, here});
  validate(goal, arms);
  const GoalMatch m = match_goal(arms, goal, q, 0.005);
  EXPECT_TRUE(m.met());
  EXPECT_EQ(m.index, 1);
  // Neither met: the nearest by its tolerance.
  const Goal none({far});
  const GoalMatch n = match_goal(arms, none, q, 0.005);
  EXPECT_FALSE(n.met());
  EXPECT_EQ(n.index, 0);
  EXPECT_NEAR(n.error.end_error, 0.3, 1e-12);
}

TEST(Goal, BadTargetsNameTheirField) {
  const VirtualArms arms = test::spatial_arms(7);
  auto message = [&](const Goal& g) {
    try {
      validate(g, arms, "goal");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(Goal::joints(Eigen::VectorXd::Zero(3))).find("goal.joints"), std::string::npos);
  EXPECT_NE(message(Goal::pose(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero())).find("goal.orientation"),
            std::string::npos);
  EXPECT_NE(message(Goal::point(Eigen::Vector3d(NAN, 0, 0))).find("goal.position[1]"), std::string::npos);
  EXPECT_NE(message(Goal()).find("goal"), std::string::npos);
  GoalTarget a, b;
  b.kind = GoalKind::Joints;
  std::mt19937 rng(7);
  b.joints = test::panda_random_q(rng);
  b.joint_tolerance = 0;
  EXPECT_NE(message(Goal({a, b})).find("goals[2].tolerance"), std::string::npos);
}

}  // namespace
}  // namespace varm
