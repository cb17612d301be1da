// Path lengths: joint space is the sum of the pieces; the end-point's trace of
// a rotation about the base is the arc, longer than its chord.

#include "varm/path_metrics.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "support/sample_arms.hpp"
#include "varm/kinematics.hpp"

namespace varm {
namespace {

TEST(PathMetrics, JointLengthIsTheSumOfThePieces) {
  const Eigen::VectorXd a = Eigen::VectorXd::Zero(3), b = Eigen::VectorXd::Constant(3, 1.0),
                        c = Eigen::VectorXd::Constant(3, -1.0);
  EXPECT_DOUBLE_EQ(joint_path_length({a}), 0.0);
  EXPECT_NEAR(joint_path_length({a, b, c}), std::sqrt(3.0) + std::sqrt(12.0), 1e-12);
}

TEST(PathMetrics, EndPointTraceOfABaseRotationIsTheArc) {
  const VirtualArms arms(test::planar_arm(5, 0.4), {}, Task::planar_xy());
  const Eigen::VectorXd a = Eigen::VectorXd::Zero(5);
  Eigen::VectorXd b = a;
  b[0] = 1.0;  // the straight arm of reach 2 m turns by 1 rad: an arc of 2 m
  const double arc = end_point_path_length(arms, {a, b}, 0.001);
  EXPECT_NEAR(arc, 2.0, 1e-4);
  EXPECT_GT(arc, 2 * 2.0 * std::sin(0.5));  // longer than the chord
  // Two waypoints as two pieces give the same length.
  Eigen::VectorXd m = a;
  m[0] = 0.5;
  EXPECT_NEAR(end_point_path_length(arms, {a, m, b}, 0.001), arc, 1e-6);
  EXPECT_DOUBLE_EQ(end_point_path_length(arms, {a}), 0.0);
}

}  // namespace
}  // namespace varm
