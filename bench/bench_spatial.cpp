// The Panda-like arm (tests/support/sample_arms.hpp, panda_chain): varm against
// KDL on the chain kdl_parser would build from robots/panda.urdf (one segment
// per URDF joint, kdl_chain.hpp), in one run. Issue 13's targets:
//   - all 15 points' Jacobian at most ONE KDL ChainJntToJacSolver call for the tip;
//   - RNEA within 1.5x of KDL's ChainIdSolver_RNE or faster.
// Also the mass matrix against ChainDynParam::JntToMass and forward dynamics
// against ChainFdSolver_RNE.

#include <random>

#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "comparison.hpp"
#include "support/kdl_chain.hpp"
#include "support/sample_arms.hpp"
#include "varm/dynamics/dynamics.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm::bench {
namespace {

struct PandaState {
  Eigen::VectorXd q, qd, qdd;
};

PandaState panda_state() {
  std::mt19937 rng(1313);
  return {test::panda_random_q(rng), test::random_q(rng, 7, 1.0), test::random_q(rng, 7, 2.0)};
}

void register_jacobian(const std::string& name, const Task& task) {
  compare(name, "ours", [=](benchmark::State& state) {
    const VirtualArms arms(test::panda_chain(), test::panda_points(), task);
    KinematicsData data(arms);
    const Eigen::VectorXd q = panda_state().q;
    auto run = [&] {
      compute_kinematics(arms, q, data);
      benchmark::DoNotOptimize(data.jacobian.data());
    };
    time_and_count(state, run);
    state.SetLabel(std::to_string(arms.rows()) + "x" + std::to_string(arms.dof()));
  });
  compare(name, "kdl_one_point", [](benchmark::State& state) {
    const KDL::Chain chain = test::panda_kdl_chain();
    KDL::ChainJntToJacSolver solver(chain);
    const KDL::JntArray q = test::to_kdl_joints(panda_state().q);
    KDL::Jacobian jac(chain.getNrOfJoints());
    auto run = [&] {
      solver.JntToJac(q, jac);
      benchmark::DoNotOptimize(jac.data.data());
    };
    time_and_count(state, run);
    state.SetLabel("6x7 tip");
  });
}

const bool spatial_registered = [] {
  register_jacobian("jacobian/panda/15_points_xyz", Task::spatial_xyz());
  register_jacobian("jacobian/panda/15_points_6d", Task::spatial_full());

  const Eigen::Vector3d gravity(0, 0, -9.81);
  compare("rnea/panda", "ours", [=](benchmark::State& state) {
    const Chain chain = test::panda_chain();
    DynamicsData data(chain);
    const PandaState s = panda_state();
    Eigen::VectorXd tau(7);
    auto run = [&] {
      inverse_dynamics(chain, data, s.q, s.qd, s.qdd, gravity, tau);
      benchmark::DoNotOptimize(tau.data());
    };
    time_and_count(state, run);
  });
  compare("rnea/panda", "kdl_rne", [=](benchmark::State& state) {
    const KDL::Chain chain = test::panda_kdl_chain();
    KDL::ChainIdSolver_RNE solver(chain, test::to_kdl(gravity));
    const PandaState s = panda_state();
    const KDL::JntArray q = test::to_kdl_joints(s.q), qd = test::to_kdl_joints(s.qd),
                        qdd = test::to_kdl_joints(s.qdd);
    KDL::JntArray tau(7);
    const KDL::Wrenches f_ext(chain.getNrOfSegments(), KDL::Wrench::Zero());
    auto run = [&] {
      solver.CartToJnt(q, qd, qdd, f_ext, tau);
      benchmark::DoNotOptimize(tau.data.data());
    };
    time_and_count(state, run);
  });

  compare("crba/panda", "ours", [=](benchmark::State& state) {
    const Chain chain = test::panda_chain();
    DynamicsData data(chain);
    const Eigen::VectorXd q = panda_state().q;
    auto run = [&] {
      mass_matrix(chain, data, q);
      benchmark::DoNotOptimize(data.mass_matrix.data());
    };
    time_and_count(state, run);
  });
  compare("crba/panda", "kdl_jnt_to_mass", [=](benchmark::State& state) {
    const KDL::Chain chain = test::panda_kdl_chain();
    KDL::ChainDynParam param(chain, test::to_kdl(gravity));
    const KDL::JntArray q = test::to_kdl_joints(panda_state().q);
    KDL::JntSpaceInertiaMatrix mass(7);
    auto run = [&] {
      param.JntToMass(q, mass);
      benchmark::DoNotOptimize(mass.data.data());
    };
    time_and_count(state, run);
  });
  compare("forward_dynamics/panda", "ours", [=](benchmark::State& state) {
    const Chain chain = test::panda_chain();
    DynamicsData data(chain);
    const PandaState s = panda_state();
    Eigen::VectorXd qdd(7);
    auto run = [&] {
      benchmark::DoNotOptimize(forward_dynamics(chain, data, s.q, s.qd, s.qdd, gravity, qdd));
      benchmark::DoNotOptimize(qdd.data());
    };
    time_and_count(state, run);
  });
  compare("forward_dynamics/panda", "kdl_fd_rne", [=](benchmark::State& state) {
    const KDL::Chain chain = test::panda_kdl_chain();
    KDL::ChainFdSolver_RNE solver(chain, test::to_kdl(gravity));
    const PandaState s = panda_state();
    const KDL::JntArray q = test::to_kdl_joints(s.q), qd = test::to_kdl_joints(s.qd),
                        tau = test::to_kdl_joints(s.qdd);
    KDL::JntArray qdd(7);
    const KDL::Wrenches f_ext(chain.getNrOfSegments(), KDL::Wrench::Zero());
    auto run = [&] {
      solver.CartToJnt(q, qd, tau, f_ext, qdd);
      benchmark::DoNotOptimize(qdd.data.data());
    };
    time_and_count(state, run);
  });
  return true;
}();

}  // namespace
}  // namespace varm::bench
