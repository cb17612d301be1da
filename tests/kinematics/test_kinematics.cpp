#include "varm/kinematics/kinematics.hpp"

#include <random>

#include <gtest/gtest.h>
#include <kdl/chain.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "support/kdl_chain.hpp"
#include "support/sample_arms.hpp"

namespace varm {
namespace {

using test::random_chain;
using test::random_points;
using test::random_q;
using test::to_kdl;

// Angular displacement between two rotations, as a vector (log map of Ra Rb^T).
Eigen::Vector3d rotation_difference(const Eigen::Matrix3d& ra, const Eigen::Matrix3d& rb) {
  const Eigen::AngleAxisd aa(ra * rb.transpose());
  return aa.angle() * aa.axis();
}

// Task coordinates of all points, stacked; rotation rows are filled by the caller.
void check_against_finite_differences(const VirtualArms& arms, const Eigen::VectorXd& q) {
  KinematicsData data(arms), plus(arms), minus(arms);
  compute_kinematics(arms, q, data);
  const int l = arms.task_dim(), n = arms.num_points(), m = arms.dof();
  const double h = 1e-6;
  Eigen::MatrixXd fd(l * n, m);
  for (int j = 0; j < m; ++j) {
    Eigen::VectorXd qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    compute_positions(arms, qp, plus);
    compute_positions(arms, qm, minus);
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d dp = (plus.points.col(i) - minus.points.col(i)) / (2 * h);
      const Eigen::Vector3d dw =
          rotation_difference(point_frame(arms, plus, i).linear(), point_frame(arms, minus, i).linear()) /
          (2 * h);
      Eigen::Matrix<double, 6, 1> twist;
      twist << dp, dw;
      for (int r = 0; r < l; ++r) fd(i * l + r, j) = twist[static_cast<int>(arms.task().axis(r))];
      if (arms.chain().is_planar())
        for (int r = 0; r < l; ++r)
          if (arms.task().axis(r) == TaskAxis::RZ) {
            const int k = arms.point(i).link0;
            fd(i * l + r, j) = (plus.link_angles[k] - minus.link_angles[k]) / (2 * h);
          }
    }
  }
  EXPECT_LT((data.jacobian - fd).cwiseAbs().maxCoeff(), 1e-7)
      << "m = " << m << ", n = " << n << "\nJ =\n" << data.jacobian << "\nFD =\n" << fd;
  // The block of a point on link k is zero beyond column k (eq. 3's structure).
  for (int i = 0; i < n; ++i) {
    const int k = arms.point(i).link0;
    if (k + 1 < m) {
      EXPECT_EQ(data.jacobian.block(i * l, k + 1, l, m - k - 1).cwiseAbs().maxCoeff(), 0.0);
    }
  }
}

TEST(Kinematics, JacobianMatchesFiniteDifferencesPlanar) {
  std::mt19937 rng(1);
  for (int links = 1; links <= 30; ++links) {
    const Chain chain = random_chain(rng, links, true);
    for (const Task& task : {Task::planar_xy(), Task::planar_xyphi()}) {
      const VirtualArms arms(chain, random_points(rng, links, 1 + links / 2, true), task);
      check_against_finite_differences(arms, random_q(rng, links));
    }
  }
}

TEST(Kinematics, JacobianMatchesFiniteDifferencesSpatial) {
  std::mt19937 rng(2);
  for (int links = 1; links <= 30; ++links) {
    const Chain chain = random_chain(rng, links, false);
    for (const Task& task : {Task::spatial_xyz(), Task::spatial_full()}) {
      const VirtualArms arms(chain, random_points(rng, links, 1 + links / 2, false), task);
      check_against_finite_differences(arms, random_q(rng, links));
    }
  }
}

TEST(Kinematics, JacobianMatchesKdlOnJointsAndTip) {
  std::mt19937 rng(3);
  for (int links : {1, 2, 5, 7, 12, 30}) {
    for (bool planar : {true, false}) {
      const Chain chain = random_chain(rng, links, planar);
      std::vector<PointSpec> pts;
      for (int k = 2; k <= links; ++k) pts.push_back(PointSpec::on_joint(k));
      // Planar chains: rows vx, vy, wz of KDL's Jacobian.
      const VirtualArms arms(chain, pts, planar ? Task::planar_xyphi() : Task::spatial_full());
      const int l = arms.task_dim();
      const Eigen::VectorXd q = random_q(rng, links);
      KinematicsData data(arms);
      compute_kinematics(arms, q, data);

      const KDL::Chain kchain = to_kdl(chain);
      KDL::ChainJntToJacSolver solver(kchain);
      KDL::JntArray kq(static_cast<unsigned>(links));
      for (int j = 0; j < links; ++j) kq(static_cast<unsigned>(j)) = q[j];
      KDL::Jacobian kjac(static_cast<unsigned>(links));
      for (int i = 0; i < arms.num_points(); ++i) {
        const bool tip = i == arms.num_points() - 1;
        // Point i is joint k = i + 2: the tip of the first 2k segments (see to_kdl).
        const int segment = tip ? 1 + 2 * links : 2 * (i + 2);
        ASSERT_EQ(solver.JntToJac(kq, kjac, segment), 0);
        for (int r = 0; r < l; ++r)
          for (int j = 0; j < links; ++j)
            EXPECT_NEAR(data.jacobian(i * l + r, j),
                        kjac(static_cast<unsigned>(arms.task().axis(r)), static_cast<unsigned>(j)), 1e-12)
                << "links " << links << " point " << i << " row " << r << " col " << j;
      }
    }
  }
}

TEST(Kinematics, ForceMappingAgreesWithVirtualWork) {
  // Eq. (4): tau = J^T F_v, so F_v . dX = tau . dtheta for a small step dtheta.
  // dX is taken as a central difference, (X(q + dq) - X(q - dq)) / 2, so the
  // two sides agree to third order in |dq|.
  std::mt19937 rng(4);
  for (bool planar : {true, false}) {
    const int links = 9;
    const Chain chain = random_chain(rng, links, planar);
    const VirtualArms arms(chain, random_points(rng, links, 6, planar),
                           planar ? Task::planar_xy() : Task::spatial_xyz());
    const Eigen::VectorXd q = random_q(rng, links);
    KinematicsData data(arms), plus(arms), minus(arms);
    compute_kinematics(arms, q, data);
    const Eigen::VectorXd f = random_q(rng, arms.rows(), 1.0);
    Eigen::VectorXd tau(links);
    joint_forces(data, f, tau);
    const Eigen::VectorXd dq = random_q(rng, links, 1e-5);
    compute_positions(arms, q + dq, plus);
    compute_positions(arms, q - dq, minus);
    double work_points = 0;
    const int l = arms.task_dim();
    for (int i = 0; i < arms.num_points(); ++i)
      for (int r = 0; r < l; ++r) {
        const int a = static_cast<int>(arms.task().axis(r));
        work_points += f[i * l + r] * (plus.points(a, i) - minus.points(a, i)) / 2;
      }
    const double work_joints = tau.dot(dq);
    EXPECT_NEAR(work_points, work_joints, 1e-7 * tau.norm() * dq.norm());
  }
}

TEST(Kinematics, PointsOnJointsCoincideWithJointPositions) {
  // For revolute joints; a point on a prismatic joint stays on the link before it.
  std::mt19937 rng(5);
  std::vector<LinkSpec> links = random_chain(rng, 6, false).links();
  for (LinkSpec& l : links) l.joint = JointType::Revolute;
  const Chain chain(links);
  std::vector<PointSpec> pts;
  for (int k = 2; k <= 6; ++k) pts.push_back(PointSpec::on_joint(k));
  const VirtualArms arms(chain, pts, Task::spatial_xyz());
  KinematicsData data(arms);
  compute_positions(arms, random_q(rng, 6), data);
  for (int k = 2; k <= 6; ++k)
    EXPECT_LT((data.points.col(k - 2) - data.joint_positions.col(k - 1)).norm(), 1e-12);
  EXPECT_LT((data.points.col(5) - data.joint_positions.col(6)).norm(), 1e-12);
}

}  // namespace
}  // namespace varm
