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

// A URDF-style chain: every length 0, each placement (with rpy) in the joint's
// origin, two joints at one point, a prismatic joint, a tip transform.
Chain urdf_style_chain(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<LinkSpec> specs;
  for (int k = 0; k < 7; ++k) {
    LinkSpec s;
    s.length = 0.0;
    s.joint = k == 4 ? JointType::Prismatic : JointType::Revolute;
    s.axis = k % 2 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    s.origin.linear() = (Eigen::AngleAxisd(u(rng) * 3, Eigen::Vector3d::UnitZ()) *
                         Eigen::AngleAxisd(u(rng) * 3, Eigen::Vector3d::UnitY()) *
                         Eigen::AngleAxisd(u(rng) * 3, Eigen::Vector3d::UnitX()))
                            .toRotationMatrix();
    // Joints 3 and 6 sit where joints 2 and 5 are (Panda-like): links 2 and 5 have no length.
    if (k != 2 && k != 5) s.origin.translation() = 0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    specs.push_back(s);
  }
  Eigen::Isometry3d tip = Eigen::Isometry3d::Identity();
  tip.linear() = Eigen::AngleAxisd(-M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  tip.translation() << 0.0, 0.0, 0.2103;
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() << 0.1, -0.2, 0.3;
  return Chain(specs, base, tip);
}

TEST(Kinematics, UrdfStyleChainFollowsThePointConventions) {
  std::mt19937 rng(6);
  for (int trial = 0; trial < 20; ++trial) {
    const Chain chain = urdf_style_chain(rng);
    std::vector<PointSpec> pts;
    for (int k = 2; k <= 7; ++k) pts.push_back(PointSpec::on_joint(k));
    for (int k = 1; k <= 7; ++k) pts.push_back(PointSpec::on_link(k, 0.25));
    const VirtualArms arms(chain, pts, Task::spatial_xyz());
    const Eigen::VectorXd q = random_q(rng, 7);
    KinematicsData data(arms);
    compute_kinematics(arms, q, data);
    // F_k = F_{k-1} * origin_k * motion_k(q_k), by 4x4 products.
    Eigen::Matrix4d f = chain.base().matrix();
    std::vector<Eigen::Matrix4d, Eigen::aligned_allocator<Eigen::Matrix4d>> frames;
    std::vector<Eigen::Vector3d, Eigen::aligned_allocator<Eigen::Vector3d>> placements;
    for (int k = 0; k < 7; ++k) {
      const LinkSpec& l = chain.link(k);
      f = f * l.origin.matrix();
      placements.push_back(f.block<3, 1>(0, 3));  // joint k's origin before its motion
      Eigen::Matrix4d motion = Eigen::Matrix4d::Identity();
      if (l.joint == JointType::Revolute)
        motion.block<3, 3>(0, 0) = Eigen::AngleAxisd(q[k], l.axis).toRotationMatrix();
      else
        motion.block<3, 1>(0, 3) = q[k] * l.axis;
      f = f * motion;
      frames.push_back(f);
    }
    const Eigen::Matrix4d tip = f * chain.tip().matrix();
    EXPECT_LT((data.tip.matrix() - tip).cwiseAbs().maxCoeff(), 1e-12);
    const int n = arms.num_points();
    // The actual end-point is the tip's origin, and so is the last link's end.
    EXPECT_LT((data.points.col(n - 1) - tip.block<3, 1>(0, 3)).norm(), 1e-12);
    EXPECT_LT((data.link_ends.col(6) - tip.block<3, 1>(0, 3)).norm(), 1e-12);
    for (int k = 2; k <= 7; ++k) {
      // {joint: k}: joint k's origin before its own motion, and link k-1's end.
      EXPECT_LT((data.points.col(k - 2) - placements[static_cast<size_t>(k - 1)]).norm(), 1e-12);
      EXPECT_LT((data.link_ends.col(k - 2) - placements[static_cast<size_t>(k - 1)]).norm(), 1e-12);
    }
    for (int k = 1; k <= 7; ++k) {
      // {link: k, at: 0.25}: a quarter of the way from F_k's origin to the segment's end.
      const Eigen::Vector3d start = frames[static_cast<size_t>(k - 1)].block<3, 1>(0, 3);
      const Eigen::Vector3d end = data.link_ends.col(k - 1);
      EXPECT_LT((data.points.col(5 + k) - (0.75 * start + 0.25 * end)).norm(), 1e-12) << "link " << k;
      EXPECT_LT((data.joint_positions.col(k - 1) - start).norm(), 1e-12);
    }
    // Links 2 and 5 have no length: their points are at the next joint.
    EXPECT_EQ(chain.segment_length(1), 0.0);
    EXPECT_LT((data.points.col(5 + 2) - data.points.col(1)).norm(), 1e-12);
    EXPECT_LT((data.points.col(5 + 5) - data.points.col(4)).norm(), 1e-12);
    check_against_finite_differences(arms, q);
  }
}

}  // namespace
}  // namespace varm
