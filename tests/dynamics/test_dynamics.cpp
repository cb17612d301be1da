#include "varm/dynamics/dynamics.hpp"

#include <random>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include "support/alloc_counter.hpp"
#include "support/kdl_chain.hpp"
#include "support/sample_arms.hpp"

namespace varm {
namespace {

using test::random_chain;
using test::random_q;

Eigen::VectorXd from_kdl(const KDL::JntArray& a) { return a.data; }

double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

TEST(Dynamics, MassCoriolisGravityMatchKdl) {
  std::mt19937 rng(11);
  const Eigen::Vector3d gravity(0.3, -9.81, 1.2);
  for (int links : {1, 2, 3, 5, 7, 12, 20}) {
    for (bool planar : {true, false}) {
      const Chain chain = random_chain(rng, links, planar);
      const KDL::Chain kchain = test::to_kdl(chain);
      KDL::ChainDynParam param(kchain, test::to_kdl(gravity));
      DynamicsData data(chain);
      for (int trial = 0; trial < 3; ++trial) {
        const Eigen::VectorXd q = random_q(rng, links), qd = random_q(rng, links, 2.0);
        const KDL::JntArray kq = test::to_kdl_joints(q), kqd = test::to_kdl_joints(qd);
        KDL::JntSpaceInertiaMatrix kM(static_cast<unsigned>(links));
        KDL::JntArray kc(static_cast<unsigned>(links)), kg(static_cast<unsigned>(links));
        ASSERT_GE(param.JntToMass(kq, kM), 0);
        ASSERT_GE(param.JntToCoriolis(kq, kqd, kc), 0);
        ASSERT_GE(param.JntToGravity(kq, kg), 0);

        mass_matrix(chain, data, q);
        Eigen::VectorXd c(links), g(links);
        coriolis_torques(chain, data, q, qd, c);
        gravity_torques(chain, data, q, gravity, g);
        const double scale = std::max(1.0, max_abs(kM.data));
        EXPECT_LT(max_abs(data.mass_matrix - kM.data), 1e-9 * scale) << links << " links";
        EXPECT_LT(max_abs(c - from_kdl(kc)), 1e-9 * std::max(1.0, max_abs(from_kdl(kc))))
            << links << " links";
        EXPECT_LT(max_abs(g - from_kdl(kg)), 1e-9 * std::max(1.0, max_abs(from_kdl(kg))))
            << links << " links";
      }
    }
  }
}

TEST(Dynamics, InverseDynamicsMatchesKdlRne) {
  std::mt19937 rng(12);
  const Eigen::Vector3d gravity(0, 0, -9.81);
  for (int links : {1, 4, 9, 16}) {
    for (bool planar : {true, false}) {
      const Chain chain = random_chain(rng, links, planar);
      const KDL::Chain kchain = test::to_kdl(chain);
      KDL::ChainIdSolver_RNE rne(kchain, test::to_kdl(gravity));
      DynamicsData data(chain);
      const Eigen::VectorXd q = random_q(rng, links), qd = random_q(rng, links),
                            qdd = random_q(rng, links, 3.0);
      KDL::JntArray ktau(static_cast<unsigned>(links));
      KDL::Wrenches f_ext(kchain.getNrOfSegments(), KDL::Wrench::Zero());
      ASSERT_GE(rne.CartToJnt(test::to_kdl_joints(q), test::to_kdl_joints(qd),
                              test::to_kdl_joints(qdd), f_ext, ktau),
                0);
      Eigen::VectorXd tau(links);
      inverse_dynamics(chain, data, q, qd, qdd, gravity, tau);
      EXPECT_LT(max_abs(tau - from_kdl(ktau)), 1e-9 * std::max(1.0, max_abs(from_kdl(ktau))));
    }
  }
}

TEST(Dynamics, RneaIsMassMatrixTimesAccelerationPlusBias) {
  // tau(q, qd, qdd) = M(q) qdd + tau(q, qd, 0): RNEA and CRBA agree.
  std::mt19937 rng(13);
  const Eigen::Vector3d gravity(0, -9.81, 0);
  for (int links : {2, 6, 30}) {
    const Chain chain = random_chain(rng, links, false);
    DynamicsData data(chain);
    const Eigen::VectorXd q = random_q(rng, links), qd = random_q(rng, links),
                          qdd = random_q(rng, links);
    Eigen::VectorXd full(links), bias(links);
    inverse_dynamics(chain, data, q, qd, qdd, gravity, full);
    inverse_dynamics(chain, data, q, qd, Eigen::VectorXd::Zero(links), gravity, bias);
    mass_matrix(chain, data, q);
    EXPECT_LT(max_abs(full - bias - data.mass_matrix * qdd), 1e-10 * std::max(1.0, max_abs(full)));
    // M is symmetric positive definite.
    EXPECT_LT(max_abs(data.mass_matrix - data.mass_matrix.transpose()), 1e-12);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(data.mass_matrix).eigenvalues().minCoeff(), 0);
  }
}

TEST(Dynamics, ForwardDynamicsInvertsInverseDynamics) {
  std::mt19937 rng(14);
  const Eigen::Vector3d gravity(0, -9.81, 0);
  for (int links : {1, 5, 13}) {
    for (bool planar : {true, false}) {
      const Chain chain = random_chain(rng, links, planar);
      DynamicsData data(chain);
      const Eigen::VectorXd q = random_q(rng, links), qd = random_q(rng, links),
                            tau = random_q(rng, links, 5.0);
      Eigen::VectorXd qdd(links), back(links);
      ASSERT_TRUE(forward_dynamics(chain, data, q, qd, tau, gravity, qdd));
      inverse_dynamics(chain, data, q, qd, qdd, gravity, back);
      EXPECT_LT(max_abs(back - tau), 1e-9 * std::max(1.0, max_abs(tau)));
    }
  }
}

TEST(Dynamics, EnergyRateIsPowerOfTorque) {
  // d(T + V)/dt = tau . qd along the motion; checked by central differences.
  std::mt19937 rng(15);
  const Eigen::Vector3d gravity(0, -9.81, 0);
  const Chain chain = test::paper_arm();
  DynamicsData data(chain);
  const Eigen::VectorXd q = random_q(rng, 5), qd = random_q(rng, 5), tau = random_q(rng, 5);
  Eigen::VectorXd qdd(5);
  ASSERT_TRUE(forward_dynamics(chain, data, q, qd, tau, gravity, qdd));
  const double h = 1e-6;
  auto energy = [&](double s) {
    const Eigen::VectorXd qs = q + s * qd + 0.5 * s * s * qdd, qds = qd + s * qdd;
    return kinetic_energy(chain, data, qs, qds) + potential_energy(chain, qs, gravity);
  };
  const double rate = (energy(h) - energy(-h)) / (2 * h);
  EXPECT_NEAR(rate, tau.dot(qd), 1e-6 * std::max(1.0, std::abs(tau.dot(qd))));
  // The gravity torques are the gradient of the potential energy.
  Eigen::VectorXd g(5);
  gravity_torques(chain, data, q, gravity, g);
  for (int j = 0; j < 5; ++j) {
    Eigen::VectorXd qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    EXPECT_NEAR(g[j], (potential_energy(chain, qp, gravity) - potential_energy(chain, qm, gravity)) / (2 * h),
                1e-6);
  }
}

TEST(Dynamics, SingularMassMatrixIsReported) {
  // A massless, inertia-free last link: M is singular.
  std::vector<PlanarLink> links(3, {0.4, 0.5, 0.2, 0.0067});
  links.back() = {0.4, 0.0, 0.0, 0.0};
  const Chain chain = make_planar_chain(links);
  DynamicsData data(chain);
  Eigen::VectorXd qdd(3);
  EXPECT_FALSE(forward_dynamics(chain, data, Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3),
                                Eigen::VectorXd::Ones(3), Eigen::Vector3d::Zero(), qdd));
}

TEST(Dynamics, ForwardDynamicsAllocatesNothing) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting unavailable";
  std::mt19937 rng(16);
  const Chain chain = random_chain(rng, 7, false);
  DynamicsData data(chain);
  const Eigen::VectorXd q = random_q(rng, 7), qd = random_q(rng, 7), tau = random_q(rng, 7);
  Eigen::VectorXd qdd(7);
  const Eigen::Vector3d gravity(0, 0, -9.81);
  test::AllocationCounter counter;
  const bool ok = forward_dynamics(chain, data, q, qd, tau, gravity, qdd);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(ok);
}

}  // namespace
}  // namespace varm
