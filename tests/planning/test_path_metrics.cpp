// Path lengths: joint space is the sum of the pieces; the end-point's trace of
// a rotation about the base is the arc, longer than its chord.

#include "varm/planning/path_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "support/sample_arms.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/planning/path_check.hpp"
#include "varm/planning/planar.hpp"

namespace varm {
namespace {

TEST(PathMetrics, JointLengthIsTheSumOfThePieces) {
  const Eigen::VectorXd a = Eigen::VectorXd::Zero(3), b = Eigen::VectorXd::Constant(3, 1.0),
                        c = Eigen::VectorXd::Constant(3, -1.0);
  EXPECT_DOUBLE_EQ(joint_path_length({a}), 0.0);
  EXPECT_NEAR(joint_path_length({a, b, c}), std::sqrt(3.0) + std::sqrt(12.0), 1e-12);
  // Per joint: each joint's travel, out and back counted.
  Eigen::VectorXd d = a;
  d[2] = 0.5;
  const Eigen::VectorXd per = joint_path_lengths({a, b, d});
  ASSERT_EQ(per.size(), 3);
  EXPECT_NEAR(per[0], 2.0, 1e-12);
  EXPECT_NEAR(per[2], 1.5, 1e-12);
  EXPECT_EQ(joint_path_lengths({}).size(), 0);
  EXPECT_EQ(joint_path_lengths({a}), Eigen::VectorXd::Zero(3));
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

// The trace sampled with the forward kinematics at the same samples.
double reference_trace(const VirtualArms& arms, const Eigen::VectorXd& a, const Eigen::VectorXd& b, double spacing) {
  KinematicsData d(arms);
  const int tip = arms.num_points() - 1;
  const int samples = std::max(1, static_cast<int>(std::ceil(motion_bound(arms, a, b) / spacing)));
  compute_positions(arms, a, d);
  Eigen::Vector2d last = d.points.col(tip).head<2>();
  double length = 0.0;
  for (int s = 1; s <= samples; ++s) {
    compute_positions(arms, a + (b - a) * (static_cast<double>(s) / samples), d);
    length += (d.points.col(tip).head<2>() - last).norm();
    last = d.points.col(tip).head<2>();
  }
  return length;
}

TEST(PathMetrics, TurningVectorsGiveTheForwardKinematicsTrace) {
  // Planar revolute chains with offset and rotated joint origins, both axis
  // signs and a moved base: the trace without trigonometry per sample equals
  // the one from the forward kinematics.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const int m = 2 + trial % 7;
    std::vector<LinkSpec> links(static_cast<size_t>(m));
    for (LinkSpec& l : links) {
      l.length = 0.2 + 0.3 * (u(rng) + 1);
      l.axis = u(rng) > 0 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d(-Eigen::Vector3d::UnitZ());
      l.origin = Eigen::Isometry3d::Identity();
      l.origin.linear() = Eigen::AngleAxisd(0.5 * u(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
      l.origin.translation() << 0.1 * u(rng), 0.1 * u(rng), 0.0;
    }
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.translation() << u(rng), u(rng), 0.0;
    base.linear() = Eigen::AngleAxisd(u(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const VirtualArms arms(Chain(links, base), {}, Task::planar_xy());
    ASSERT_TRUE(arms.chain().is_planar());
    const Eigen::VectorXd a = test::random_q(rng, m), b = a + 0.7 * test::random_q(rng, m);
    TraceWorkspace ws(arms);
    ASSERT_TRUE(ws.rotating);
    const double ref = reference_trace(arms, a, b, 0.002);
    EXPECT_NEAR(end_point_piece_length(arms, a, b, 0.002, ws), ref, 1e-9 * (1 + ref));
    EXPECT_NEAR(end_point_path_length(arms, {a, b}), ref, 1e-9 * (1 + ref));
    // With a limit it stops early, past the limit.
    const double partial = end_point_piece_length(arms, a, b, 0.002, ws, 0.5 * ref);
    EXPECT_GT(partial, 0.5 * ref);
    EXPECT_LE(partial, ref + 1e-9);
  }
}

// The same in space, every coordinate of the end-point.
double reference_trace_3d(const VirtualArms& arms, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                          double spacing) {
  KinematicsData d(arms);
  const int tip = arms.num_points() - 1;
  const int samples = std::max(1, static_cast<int>(std::ceil(motion_bound(arms, a, b) / spacing)));
  compute_positions(arms, a, d);
  Eigen::Vector3d last = d.points.col(tip);
  double length = 0.0;
  for (int s = 1; s <= samples; ++s) {
    compute_positions(arms, a + (b - a) * (static_cast<double>(s) / samples), d);
    length += (d.points.col(tip) - last).norm();
    last = d.points.col(tip);
  }
  return length;
}

TEST(PathMetrics, TurnedJointRotationsGiveTheForwardKinematicsTraceInSpace) {
  // Random spatial chains (revolute and prismatic joints, moved bases) and
  // the Panda-like arm, pieces of up to several radians: the trace from
  // rotations turned per sample equals the one from the forward kinematics.
  std::mt19937 rng(12);
  for (int trial = 0; trial < 30; ++trial) {
    const Chain chain = trial % 5 == 0 ? test::panda_like_chain() : test::random_chain(rng, 2 + trial % 7, false);
    ASSERT_FALSE(chain.is_planar());
    const VirtualArms arms(chain, {}, Task::spatial_xyz());
    const int m = chain.dof();
    const Eigen::VectorXd a = test::random_q(rng, m), b = a + (trial % 2 ? 2.0 : 0.3) * test::random_q(rng, m);
    TraceWorkspace ws(arms);
    for (const double spacing : {0.002, 0.03}) {
      const double ref = reference_trace_3d(arms, a, b, spacing);
      EXPECT_GT(ref, 0.0);
      EXPECT_NEAR(end_point_piece_length(arms, a, b, spacing, ws), ref, 1e-9 * (1 + ref)) << "trial " << trial;
      const double partial = end_point_piece_length(arms, a, b, spacing, ws, 0.5 * ref);
      EXPECT_GT(partial, 0.5 * ref);
      EXPECT_LE(partial, ref + 1e-9);
    }
  }
}

// The adaptive trace: an inscribed polygon (at least the chord, at most a
// dense sampling's length up to rounding: the trace is at least as long as
// both), within its tolerance of the dense sampling on pieces of up to
// several radians; with a limit it stops past it, and a limit it never
// reaches changes nothing.
TEST(PathMetrics, TheAdaptiveTraceIsWithinItsToleranceOfADenseSampling) {
  std::mt19937 rng(29);
  for (int trial = 0; trial < 40; ++trial) {
    const Chain chain = trial % 4 == 0 ? test::panda_like_chain() : test::random_chain(rng, 2 + trial % 7, false);
    const VirtualArms arms(chain, {}, Task::spatial_xyz());
    const int m = chain.dof();
    const Eigen::VectorXd a = test::random_q(rng, m), b = a + (trial % 2 ? 2.0 : 0.3) * test::random_q(rng, m);
    TraceWorkspace ws(arms);
    const double dense = end_point_piece_length(arms, a, b, 1e-4, ws);
    ASSERT_GT(dense, 0.0);
    for (const double tolerance : {0.002, 0.02}) {
      SCOPED_TRACE(testing::Message() << "trial " << trial << " tolerance " << tolerance);
      const double spacing = 0.03;
      const double adaptive = end_point_piece_length_adaptive(arms, a, b, spacing, tolerance, ws);
      KinematicsData d(arms);
      compute_positions(arms, a, d);
      const Eigen::Vector3d pa = d.points.col(arms.num_points() - 1);
      compute_positions(arms, b, d);
      const double chord = (d.points.col(arms.num_points() - 1) - pa).norm();
      EXPECT_GE(adaptive, chord * (1 - 1e-12));
      EXPECT_LE(adaptive, dense * (1 + 1e-9) + 1e-12);
      EXPECT_GE(adaptive, dense * (1 - tolerance));
      // The same piece with a limit: past it, no more than the whole.
      const double partial = end_point_piece_length_adaptive(arms, a, b, spacing, tolerance, ws, 0.5 * adaptive);
      EXPECT_GT(partial, 0.5 * adaptive);
      EXPECT_LE(partial, adaptive * (1 + 1e-12));
      EXPECT_EQ(end_point_piece_length_adaptive(arms, a, b, spacing, tolerance, ws, 2 * adaptive), adaptive);
    }
  }
}

}  // namespace
}  // namespace varm
