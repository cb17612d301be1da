// tests/support/kdl_chain.hpp on the URDF arms (robots/ur5.urdf and
// robots/panda.urdf, whose joints carry origins with rotations): KDL's forward
// kinematics of to_kdl(chain) equals varm's at every joint and at the tip on
// random q within the limits, and, for the Panda, equals that of the chain KDL
// builds from the DH table alone (panda_kdl_chain), which knows nothing of
// varm's Chain. The IK benchmark (bench/ik_bench.cpp) checks answers with these FKs.

#include <random>
#include <string>

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>

#include "support/kdl_chain.hpp"
#include "varm/io/read/urdf.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm::test {
namespace {

const std::string kKdlTestRobots = std::string(VARM_SOURCE_DIR) + "/robots/";

Eigen::Matrix4d kdl_frame_matrix(const KDL::Frame& f) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m(r, c) = f.M(r, c);
    m(r, 3) = f.p(r);
  }
  return m;
}

Eigen::VectorXd uniform_q_within_limits(std::mt19937& rng, const Chain& chain) {
  Eigen::VectorXd q(chain.dof());
  for (int k = 0; k < chain.dof(); ++k) {
    const JointLimits l = chain.link(k).limits.value();
    q[k] = std::uniform_real_distribution<double>(l.lower, l.upper)(rng);
  }
  return q;
}

double max_abs_4x4(const Eigen::Matrix4d& a) { return a.cwiseAbs().maxCoeff(); }

void expect_kdl_fk_equals_varms(const std::string& file, const std::string& base, const std::string& tip, int dof) {
  const Chain chain = io::load_urdf(kKdlTestRobots + file, base, tip).chain();
  ASSERT_EQ(chain.dof(), dof);
  const VirtualArms arms(chain, {}, Task::spatial_full());
  const KDL::Chain kchain = to_kdl(chain);
  ASSERT_EQ(kchain.getNrOfJoints(), static_cast<unsigned>(dof));
  KDL::ChainFkSolverPos_recursive fk(kchain);
  KinematicsData data(arms);
  std::mt19937 rng(16);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = uniform_q_within_limits(rng, chain);
    compute_positions(arms, q, data);
    const KDL::JntArray kq = to_kdl_joints(q);
    KDL::Frame f;
    ASSERT_GE(fk.JntToCart(kq, f), 0);
    EXPECT_LT(max_abs_4x4(kdl_frame_matrix(f) - data.tip.matrix()), 1e-12) << file << " trial " << trial;
    for (int k = 0; k < dof; ++k) {
      // The first 2k + 3 segments (base, then origin and motion per link) end at E_{k+1}.
      ASSERT_GE(fk.JntToCart(kq, f, 2 * k + 3), 0);
      const Eigen::Isometry3d e =
          data.frames[static_cast<size_t>(k)] * Eigen::Translation3d(chain.link(k).length, 0, 0);
      EXPECT_LT(max_abs_4x4(kdl_frame_matrix(f) - e.matrix()), 1e-12) << file << " joint " << k + 1;
    }
  }
}

TEST(KdlChain, Ur5ForwardKinematicsEqualsVarms) { expect_kdl_fk_equals_varms("ur5.urdf", "base_link", "tool0", 6); }

TEST(KdlChain, PandaForwardKinematicsEqualsVarms) {
  expect_kdl_fk_equals_varms("panda.urdf", "panda_link0", "panda_hand_tcp", 7);
}

TEST(KdlChain, PandaChainFromUrdfEqualsTheDhChain) {
  const Chain chain = io::load_urdf(kKdlTestRobots + "panda.urdf", "panda_link0", "panda_hand_tcp").chain();
  const KDL::Chain from_urdf = to_kdl(chain);  // the FK solvers keep a reference to their chain
  KDL::ChainFkSolverPos_recursive from_urdf_fk(from_urdf);
  const KDL::Chain dh = panda_kdl_chain();
  KDL::ChainFkSolverPos_recursive dh_fk(dh);
  std::mt19937 rng(17);
  for (int trial = 0; trial < 50; ++trial) {
    const KDL::JntArray kq = to_kdl_joints(uniform_q_within_limits(rng, chain));
    KDL::Frame a, b;
    ASSERT_GE(from_urdf_fk.JntToCart(kq, a), 0);
    ASSERT_GE(dh_fk.JntToCart(kq, b), 0);
    EXPECT_LT(max_abs_4x4(kdl_frame_matrix(a) - kdl_frame_matrix(b)), 1e-12) << "trial " << trial;
  }
}

}  // namespace
}  // namespace varm::test
