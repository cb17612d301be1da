// PD gains from the arm's own inertia (dynamics/inertia_gains.hpp). Properties:
// at the configuration they are derived at, the held law's damping margin
// Tc lambda_max(M^-1 B) is the asked one and Tc K/B is at most a quarter of
// it (that it stays below 2 along a run: tests/io/run/test_react_run.cpp);
// from a mass matrix already computed the same, allocating nothing; the
// default constant gains of `simulate` are not (the UR5's light wrist); bad
// input names its field.

#include "varm/dynamics/inertia_gains.hpp"

#include <cmath>
#include <cstddef>
#include <random>
#include <string>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "support/alloc_counter.hpp"
#include "support/sample_arms.hpp"
#include "varm/dynamics/dynamics.hpp"
#include "varm/error.hpp"
#include "varm/io/read/urdf.hpp"

namespace varm {
namespace {

Chain inertia_gains_ur5() {
  return io::load_urdf(std::string(VARM_SOURCE_DIR) + "/robots/ur5.urdf", "base_link", "tool0").chain();
}
Chain inertia_gains_panda() {
  return io::load_urdf(std::string(VARM_SOURCE_DIR) + "/robots/panda.urdf", "panda_link0", "panda_hand_tcp").chain();
}

Eigen::VectorXd inertia_gains_random_q(const Chain& chain, std::mt19937& rng) {
  Eigen::VectorXd q(chain.dof());
  for (int j = 0; j < chain.dof(); ++j) {
    const auto& lim = chain.link(j).limits;
    const double lo = lim ? std::max(lim->lower, -M_PI) : -M_PI, hi = lim ? std::min(lim->upper, M_PI) : M_PI;
    q[j] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

TEST(InertiaGains, TheMarginIsTheAskedOneWhereTheyAreDerived) {
  std::mt19937 rng(31);
  for (const Chain& chain : {inertia_gains_panda(), inertia_gains_ur5()}) {
    for (const double tc : {0.001, 0.002}) {
      for (int start = 0; start < 20; ++start) {
        const Eigen::VectorXd q0 = inertia_gains_random_q(chain, rng);
        const InertiaGains g = inertia_gains(chain, q0, tc);
        ASSERT_GE(g.coupling, 1.0 - 1e-12);
        EXPECT_NEAR(damping_margin(chain, q0, g.gains.b, tc), 0.25, 1e-9);
        // Tc K_j / B_j = omega Tc / (2 zeta) <= mu / 4.
        EXPECT_LE(tc * g.gains.k.cwiseQuotient(g.gains.b).maxCoeff(), 0.25 / 4 + 1e-12);
        EXPECT_GT(g.gains.k.minCoeff(), 0.0);
      }
    }
  }
}

TEST(InertiaGains, TheConstantDefaultGainsAreUnstableOnTheUr5AndNotTheDerivedOnes) {
  // simulate's default b = 2 N m s/rad on every joint, at 1 kHz: the UR5's
  // wrist has far less inertia than 2 Tc / 2.
  const Chain ur5 = inertia_gains_ur5();
  const Eigen::VectorXd q = (Eigen::VectorXd(6) << 0.1, -1.7, 1.5, -1.6, -1.5, -0.08).finished();
  EXPECT_GT(damping_margin(ur5, q, Eigen::VectorXd::Constant(6, 2.0), 0.001), 2.0);
  EXPECT_LT(damping_margin(ur5, q, inertia_gains(ur5, q, 0.001).gains.b, 0.001), 2.0);
}

TEST(InertiaGains, OptionsScaleTheRule) {
  const Chain panda = inertia_gains_panda();
  const Eigen::VectorXd q = (Eigen::VectorXd(7) << 0, -0.785, 0, -2.356, 0, 1.571, 0.785).finished();
  InertiaGainOptions o;
  o.damping_margin = 0.5;
  o.damping_ratio = 2.0;
  const InertiaGains g = inertia_gains(panda, q, 0.001, o);
  EXPECT_NEAR(damping_margin(panda, q, g.gains.b, 0.001), 0.5, 1e-9);
  // b = 2 zeta omega M_jj and k = omega^2 M_jj: k / b = omega / (2 zeta) on every joint.
  for (int j = 0; j < 7; ++j) EXPECT_NEAR(g.gains.k[j] / g.gains.b[j], g.bandwidth / 4.0, 1e-9 * g.bandwidth);
}

template <class F>
std::string inertia_gains_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.field();
  }
  return "(no error)";
}

// The overload from a mass matrix already computed (the closed loop of `varm
// react` re-derives the gains every period from the integrator's M(q)):
// lambda_max(M^-1 D) is the generalised eigenvalue problem's (solved here
// apart), the margin the asked one, and with its buffers made once it
// allocates nothing.
TEST(InertiaGains, FromAComputedMassMatrixTheyAreTheRulesAndAllocateNothing) {
  std::mt19937 rng(7);
  for (const Chain& chain : {inertia_gains_panda(), inertia_gains_ur5()}) {
    const int m = chain.dof();
    DynamicsData dyn(chain);
    InertiaGainData data(m);
    InertiaGains g;
    g.gains.k.setZero(m);
    g.gains.b.setZero(m);
    std::size_t allocations = 0;
    for (int trial = 0; trial < 50; ++trial) {
      const Eigen::VectorXd q = inertia_gains_random_q(chain, rng);
      {
        test::AllocationCounter count;
        mass_matrix(chain, dyn, q);
        inertia_gains(dyn.mass_matrix, 0.001, data, g);
        allocations += count.count();
      }
      const Eigen::MatrixXd d = dyn.mass_matrix.diagonal().asDiagonal();
      Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(d, dyn.mass_matrix, Eigen::EigenvaluesOnly);
      ASSERT_EQ(eig.info(), Eigen::Success);
      EXPECT_NEAR(g.coupling, eig.eigenvalues().maxCoeff(), 1e-9 * g.coupling);
      EXPECT_NEAR(damping_margin(chain, q, g.gains.b, 0.001), 0.25, 1e-9);
      const InertiaGains at_q = inertia_gains(chain, q, 0.001);
      EXPECT_LE((g.gains.k - at_q.gains.k).cwiseAbs().maxCoeff(), 1e-12 * at_q.gains.k.cwiseAbs().maxCoeff());
      EXPECT_LE((g.gains.b - at_q.gains.b).cwiseAbs().maxCoeff(), 1e-12 * at_q.gains.b.cwiseAbs().maxCoeff());
    }
    if (test::allocation_counting_available()) {
      EXPECT_EQ(allocations, 0u) << m << " joints";
    }
    EXPECT_EQ(inertia_gains_error(
                  [&] { inertia_gains(Eigen::MatrixXd::Identity(m + 1, m + 1), 0.001, data, g); }),
              "mass");
    EXPECT_EQ(inertia_gains_error([&] { inertia_gains(dyn.mass_matrix, 0.0, data, g); }), "control_period");
    EXPECT_EQ(inertia_gains_error([&] { inertia_gains(Eigen::MatrixXd::Zero(m, m), 0.001, data, g); }), "arm");
  }
}

TEST(InertiaGains, BadInputNamesTheField) {
  const Chain panda = inertia_gains_panda();
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  EXPECT_EQ(inertia_gains_error([&] { inertia_gains(panda, q, 0.0); }), "control_period");
  EXPECT_EQ(inertia_gains_error([&] { inertia_gains(panda, q, std::nan("")); }), "control_period");
  EXPECT_EQ(inertia_gains_error([&] { inertia_gains(panda, Eigen::VectorXd::Zero(6), 0.001); }), "q");
  Eigen::VectorXd bad = q;
  bad[2] = INFINITY;
  EXPECT_EQ(inertia_gains_error([&] { inertia_gains(panda, bad, 0.001); }), "q");
  InertiaGainOptions o;
  o.damping_margin = 2.0;
  EXPECT_EQ(inertia_gains_error([&] { inertia_gains(panda, q, 0.001, o); }), "damping_margin");
  o = {};
  o.damping_ratio = 0.0;
  EXPECT_EQ(inertia_gains_error([&] { inertia_gains(panda, q, 0.001, o); }), "damping_ratio");
}

}  // namespace
}  // namespace varm
