// Dynamics on the general chain: the Panda-like arm (zero-length links, DH
// origins, a tip) against KDL built independently from the same DH table, and
// random general chains (zero-length links, prismatic joints, a tip) against
// KDL and against the textbook 6x6 formulation.

#include <random>

#include <gtest/gtest.h>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include "support/alloc_counter.hpp"
#include "support/kdl_chain.hpp"
#include "support/sample_arms.hpp"
#include "varm/dynamics/dynamics.hpp"
#include "varm/simulation/simulation.hpp"

namespace varm {
namespace {

double spatial_max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

// |a - b| <= tol * max|b|, entry-wise in the max norm.
::testing::AssertionResult near_relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double tol) {
  const double err = spatial_max_abs(a - b), scale = spatial_max_abs(b);
  if (err <= tol * scale) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max error " << err << " > " << tol << " * " << scale;
}

Eigen::Vector3d random_gravity(std::mt19937& rng) {
  return 9.81 * test::random_q(rng, 3, 1.0).normalized();
}

// A random spatial chain with some zero-length links (two joints at one point),
// prismatic joints and a random tip transform.
Chain general_chain(std::mt19937& rng, int links) {
  std::vector<LinkSpec> specs = test::random_chain(rng, links, false).links();
  std::uniform_int_distribution<int> coin(0, 2);
  for (LinkSpec& s : specs)
    if (coin(rng) == 0) s.length = 0.0;
  specs.front().joint = JointType::Prismatic;
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity(), tip = Eigen::Isometry3d::Identity();
  base.translation() = test::random_q(rng, 3, 0.5);
  tip.linear() = Eigen::AngleAxisd(1.1, test::random_q(rng, 3, 1.0).normalized()).toRotationMatrix();
  tip.translation() = test::random_q(rng, 3, 0.2);
  return Chain(specs, base, tip);
}

// The textbook formulation with 6x6 matrices (Featherstone, Rigid Body Dynamics
// Algorithms, ch. 5-6), as a reference for the compact one.
struct Reference6d {
  using M6 = Eigen::Matrix<double, 6, 6>;
  using V6 = Eigen::Matrix<double, 6, 1>;
  static Eigen::Matrix3d skew(const Eigen::Vector3d& p) {
    Eigen::Matrix3d s;
    s << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
    return s;
  }
  static M6 crm(const V6& v) {
    M6 out = M6::Zero();
    out.topLeftCorner<3, 3>() = out.bottomRightCorner<3, 3>() = skew(v.head<3>());
    out.bottomLeftCorner<3, 3>() = skew(v.tail<3>());
    return out;
  }
  explicit Reference6d(const Chain& chain, const Eigen::VectorXd& q) : m(chain.dof()) {
    for (int k = 0; k < m; ++k) {
      const LinkSpec& l = chain.link(k);
      Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
      if (k == 0)
        t = chain.base();
      else
        t.translation().x() = chain.link(k - 1).length;
      t = t * l.origin;
      V6 s = V6::Zero();
      if (l.joint == JointType::Revolute) {
        t.linear() = t.linear() * Eigen::AngleAxisd(q[k], l.axis).toRotationMatrix();
        s.head<3>() = l.axis;
      } else {
        t.translation() += t.linear() * (q[k] * l.axis);
        s.tail<3>() = l.axis;
      }
      const Eigen::Matrix3d rt = t.linear().transpose();
      M6 xk;
      xk << rt, Eigen::Matrix3d::Zero(), -rt * skew(t.translation()), rt;
      const Eigen::Matrix3d c = skew(l.com);
      M6 in;
      in << l.inertia - l.mass * c * c, l.mass * c, -l.mass * c, l.mass * Eigen::Matrix3d::Identity();
      x.push_back(xk);
      inertia.push_back(in);
      axis.push_back(s);
    }
  }
  Eigen::VectorXd rnea(const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, const Eigen::Vector3d& g) const {
    std::vector<V6, Eigen::aligned_allocator<V6>> f(static_cast<size_t>(m));
    V6 v = V6::Zero(), a;
    a << Eigen::Vector3d::Zero(), -g;
    for (size_t k = 0; k < static_cast<size_t>(m); ++k) {
      const V6 vj = axis[k] * qd[static_cast<int>(k)];
      v = x[k] * v + vj;
      a = x[k] * a + axis[k] * qdd[static_cast<int>(k)] + crm(v) * vj;
      f[k] = inertia[k] * a - crm(v).transpose() * inertia[k] * v;  // v x* = -crm(v)^T
    }
    Eigen::VectorXd tau(m);
    for (int k = m - 1; k >= 0; --k) {
      const size_t i = static_cast<size_t>(k);
      tau[k] = axis[i].dot(f[i]);
      if (k > 0) f[i - 1] += x[i].transpose() * f[i];
    }
    return tau;
  }
  Eigen::MatrixXd crba() const {
    std::vector<M6, Eigen::aligned_allocator<M6>> ic(inertia);
    for (int k = m - 1; k > 0; --k) {
      const size_t i = static_cast<size_t>(k);
      ic[i - 1] += x[i].transpose() * ic[i] * x[i];
    }
    Eigen::MatrixXd mm(m, m);
    for (int k = 0; k < m; ++k) {
      V6 f = ic[static_cast<size_t>(k)] * axis[static_cast<size_t>(k)];
      mm(k, k) = axis[static_cast<size_t>(k)].dot(f);
      for (int j = k; j > 0; --j) {
        f = x[static_cast<size_t>(j)].transpose() * f;
        mm(k, j - 1) = mm(j - 1, k) = axis[static_cast<size_t>(j - 1)].dot(f);
      }
    }
    return mm;
  }
  int m;
  std::vector<M6, Eigen::aligned_allocator<M6>> x, inertia;
  std::vector<V6, Eigen::aligned_allocator<V6>> axis;
};

TEST(DynamicsSpatial, PandaRneaMatchesKdl) {
  std::mt19937 rng(131);
  const Chain chain = test::panda_chain();
  const KDL::Chain kchain = test::panda_kdl_chain();
  ASSERT_EQ(kchain.getNrOfJoints(), 7u);
  DynamicsData data(chain);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d gravity = trial == 0 ? Eigen::Vector3d(0, 0, -9.81) : random_gravity(rng);
    KDL::ChainIdSolver_RNE rne(kchain, test::to_kdl(gravity));
    const Eigen::VectorXd q = test::panda_random_q(rng), qd = test::random_q(rng, 7, 2.0),
                          qdd = test::random_q(rng, 7, 5.0);
    KDL::JntArray ktau(7);
    const KDL::Wrenches f_ext(kchain.getNrOfSegments(), KDL::Wrench::Zero());
    ASSERT_GE(rne.CartToJnt(test::to_kdl_joints(q), test::to_kdl_joints(qd), test::to_kdl_joints(qdd),
                            f_ext, ktau),
              0);
    Eigen::VectorXd tau(7);
    inverse_dynamics(chain, data, q, qd, qdd, gravity, tau);
    EXPECT_TRUE(near_relative(tau, ktau.data, 1e-10)) << "trial " << trial;
  }
}

TEST(DynamicsSpatial, PandaMassCoriolisGravityMatchKdl) {
  std::mt19937 rng(132);
  const Chain chain = test::panda_chain();
  const KDL::Chain kchain = test::panda_kdl_chain();
  DynamicsData data(chain);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d gravity = random_gravity(rng);
    KDL::ChainDynParam param(kchain, test::to_kdl(gravity));
    const Eigen::VectorXd q = test::panda_random_q(rng), qd = test::random_q(rng, 7, 2.0);
    const KDL::JntArray kq = test::to_kdl_joints(q);
    KDL::JntSpaceInertiaMatrix kM(7);
    KDL::JntArray kc(7), kg(7);
    ASSERT_GE(param.JntToMass(kq, kM), 0);
    ASSERT_GE(param.JntToCoriolis(kq, test::to_kdl_joints(qd), kc), 0);
    ASSERT_GE(param.JntToGravity(kq, kg), 0);
    Eigen::VectorXd c(7), g(7);
    mass_matrix(chain, data, q);
    coriolis_torques(chain, data, q, qd, c);
    gravity_torques(chain, data, q, gravity, g);
    EXPECT_TRUE(near_relative(data.mass_matrix, kM.data, 1e-10)) << "trial " << trial;
    EXPECT_TRUE(near_relative(c, kc.data, 1e-10)) << "trial " << trial;
    EXPECT_TRUE(near_relative(g, kg.data, 1e-10)) << "trial " << trial;
  }
}

TEST(DynamicsSpatial, PandaForwardDynamicsMatchesKdl) {
  std::mt19937 rng(139);
  const Chain chain = test::panda_chain();
  const KDL::Chain kchain = test::panda_kdl_chain();
  DynamicsData data(chain);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Vector3d gravity = random_gravity(rng);
    KDL::ChainFdSolver_RNE fd(kchain, test::to_kdl(gravity));
    const Eigen::VectorXd q = test::panda_random_q(rng), qd = test::random_q(rng, 7, 2.0),
                          tau = test::random_q(rng, 7, 10.0);
    KDL::JntArray kqdd(7);
    const KDL::Wrenches f_ext(kchain.getNrOfSegments(), KDL::Wrench::Zero());
    ASSERT_GE(fd.CartToJnt(test::to_kdl_joints(q), test::to_kdl_joints(qd), test::to_kdl_joints(tau), f_ext,
                           kqdd),
              0);
    Eigen::VectorXd qdd(7);
    ASSERT_TRUE(forward_dynamics(chain, data, q, qd, tau, gravity, qdd));
    EXPECT_TRUE(near_relative(qdd, kqdd.data, 1e-9)) << "trial " << trial;
  }
}

TEST(DynamicsSpatial, PandaChainsDescribeTheSameArm) {
  // varm's chain and the KDL chain agree on every link's centre of mass (through
  // the potential energy, a sum over them) and KDL's tip is the README's TCP.
  const KDL::Chain kchain = test::panda_kdl_chain();
  KDL::ChainFkSolverPos_recursive fk(kchain);
  KDL::Frame tcp;
  ASSERT_GE(fk.JntToCart(KDL::JntArray(7), tcp), 0);
  EXPECT_NEAR(tcp.p.x(), 0.088, 1e-12);
  EXPECT_NEAR(tcp.p.y(), 0.0, 1e-12);
  EXPECT_NEAR(tcp.p.z(), 0.8226, 1e-12);
  EXPECT_NEAR(tcp.M.UnitZ().z(), -1.0, 1e-12);  // pointing down
  std::mt19937 rng(133);
  const Chain chain = test::panda_chain();
  const Eigen::Vector3d gravity(0, 0, -9.81);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = test::panda_random_q(rng);
    double kdl_energy = 0;
    for (unsigned s = 0; s < 7; ++s) {
      KDL::Frame link;
      ASSERT_GE(fk.JntToCart(test::to_kdl_joints(q), link, static_cast<int>(s) + 1), 0);
      const KDL::Vector com = link * kchain.getSegment(s).getInertia().getCOG();
      kdl_energy += kchain.getSegment(s).getInertia().getMass() * 9.81 * com.z();
    }
    EXPECT_NEAR(potential_energy(chain, q, gravity), kdl_energy, 1e-12 * std::abs(kdl_energy));
  }
}

TEST(DynamicsSpatial, GeneralChainsMatchKdl) {
  // Zero-length links, prismatic joints, arbitrary origins and a tip, against
  // KDL built from varm's chain (kdl_chain.hpp's to_kdl).
  std::mt19937 rng(134);
  for (int links : {1, 2, 3, 7, 12}) {
    const Chain chain = general_chain(rng, links);
    const KDL::Chain kchain = test::to_kdl(chain);
    DynamicsData data(chain);
    const Eigen::Vector3d gravity = random_gravity(rng);
    KDL::ChainIdSolver_RNE rne(kchain, test::to_kdl(gravity));
    KDL::ChainDynParam param(kchain, test::to_kdl(gravity));
    const Eigen::VectorXd q = test::random_q(rng, links), qd = test::random_q(rng, links, 2.0),
                          qdd = test::random_q(rng, links, 3.0);
    const KDL::JntArray kq = test::to_kdl_joints(q);
    KDL::JntArray ktau(static_cast<unsigned>(links));
    const KDL::Wrenches f_ext(kchain.getNrOfSegments(), KDL::Wrench::Zero());
    ASSERT_GE(rne.CartToJnt(kq, test::to_kdl_joints(qd), test::to_kdl_joints(qdd), f_ext, ktau), 0);
    KDL::JntSpaceInertiaMatrix kM(static_cast<unsigned>(links));
    ASSERT_GE(param.JntToMass(kq, kM), 0);
    Eigen::VectorXd tau(links);
    inverse_dynamics(chain, data, q, qd, qdd, gravity, tau);
    mass_matrix(chain, data, q);
    EXPECT_TRUE(near_relative(tau, ktau.data, 1e-10)) << links << " links";
    EXPECT_TRUE(near_relative(data.mass_matrix, kM.data, 1e-10)) << links << " links";
  }
}

TEST(DynamicsSpatial, TipCarriesNoMass) {
  // The same links and base with and without a tip transform: the same dynamics.
  std::mt19937 rng(135);
  const Chain with_tip = general_chain(rng, 6);
  const Chain without(with_tip.links(), with_tip.base());
  DynamicsData a(with_tip), b(without);
  const Eigen::VectorXd q = test::random_q(rng, 6), qd = test::random_q(rng, 6), qdd = test::random_q(rng, 6);
  Eigen::VectorXd ta(6), tb(6);
  inverse_dynamics(with_tip, a, q, qd, qdd, Eigen::Vector3d(0, 0, -9.81), ta);
  inverse_dynamics(without, b, q, qd, qdd, Eigen::Vector3d(0, 0, -9.81), tb);
  EXPECT_EQ(ta, tb);
}

TEST(DynamicsSpatial, CompactFormulationMatchesTextbook6x6) {
  // Transforms as rotation + translation and inertias as (m, h, I) give the
  // 6x6 matrix algorithms' results to rounding, planar chains included.
  std::mt19937 rng(136);
  for (int trial = 0; trial < 12; ++trial) {
    const int links = 1 + trial * 3;
    const Chain chain = trial % 3 == 0   ? test::random_chain(rng, links, true)
                        : trial % 3 == 1 ? general_chain(rng, links)
                                         : test::panda_chain();
    const int m = chain.dof();
    DynamicsData data(chain);
    const Eigen::VectorXd q = test::random_q(rng, m), qd = test::random_q(rng, m, 2.0),
                          qdd = test::random_q(rng, m, 3.0);
    const Eigen::Vector3d gravity = random_gravity(rng);
    const Reference6d ref(chain, q);
    Eigen::VectorXd tau(m);
    inverse_dynamics(chain, data, q, qd, qdd, gravity, tau);
    mass_matrix(chain, data, q);
    EXPECT_TRUE(near_relative(tau, ref.rnea(qd, qdd, gravity), 1e-12)) << m << " links";
    EXPECT_TRUE(near_relative(data.mass_matrix, ref.crba(), 1e-12)) << m << " links";
  }
}

TEST(DynamicsSpatial, FreePandaConservesEnergy) {
  // No torque, gravity: total energy constant to 1e-6 relative over 2 s of RK4.
  std::mt19937 rng(137);
  const Chain chain = test::panda_chain();
  const Eigen::Vector3d gravity(0, 0, -9.81);
  DynamicsData dyn(chain), energy_data(chain);
  Rk4Data rk4(7);
  Eigen::VectorXd q = test::panda_random_q(rng), qd = test::random_q(rng, 7, 1.0);
  const Eigen::VectorXd tau = Eigen::VectorXd::Zero(7), q0 = q;
  auto energy = [&] {
    return kinetic_energy(chain, energy_data, q, qd) + potential_energy(chain, q, gravity);
  };
  const double e0 = energy();
  const double scale = std::abs(e0) + kinetic_energy(chain, energy_data, q, qd);
  double worst = 0;
  const double h = 0.0005;
  for (int s = 0; s < 4000; ++s) {
    ASSERT_TRUE(rk4_step(chain, dyn, rk4, tau, gravity, h, q, qd));
    if (s % 50 == 49) worst = std::max(worst, std::abs(energy() - e0));
  }
  EXPECT_LT(worst / scale, 1e-6);
  EXPECT_GT((q - q0).norm(), 0.5);  // it really moved (it falls)
}

TEST(DynamicsSpatial, PandaDynamicsAllocatesNothing) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting unavailable";
  std::mt19937 rng(138);
  const Chain chain = test::panda_chain();
  DynamicsData data(chain);
  const Eigen::VectorXd q = test::panda_random_q(rng), qd = test::random_q(rng, 7),
                        tau = test::random_q(rng, 7);
  Eigen::VectorXd out(7), qdd(7);
  const Eigen::Vector3d gravity(0, 0, -9.81);
  test::AllocationCounter counter;
  inverse_dynamics(chain, data, q, qd, tau, gravity, out);
  mass_matrix(chain, data, q);
  coriolis_torques(chain, data, q, qd, out);
  gravity_torques(chain, data, q, gravity, out);
  const bool ok = forward_dynamics(chain, data, q, qd, tau, gravity, qdd);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(ok);
}

}  // namespace
}  // namespace varm
