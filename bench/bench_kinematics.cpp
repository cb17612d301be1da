// Kinematics + concatenated Jacobian + solve, side by side with KDL's tip Jacobian.

#include <benchmark/benchmark.h>
#include <kdl/chain.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "varm/inverse_kinematics.hpp"
#include "varm/kinematics.hpp"

namespace {

using namespace varm;

std::vector<PointSpec> paper_points(int links) {
  std::vector<PointSpec> pts;
  for (int k = 1; k <= links; ++k) {
    pts.push_back(PointSpec::on_link(k, 0.5));
    if (k < links) pts.push_back(PointSpec::on_joint(k + 1));
  }
  return pts;
}

VirtualArms planar_problem(int links, const Task& task) {
  return VirtualArms(make_planar_chain(std::vector<PlanarLink>(static_cast<size_t>(links),
                                                               {0.4, 0.5, 0.2, 0.0067})),
                     paper_points(links), task);
}

Eigen::VectorXd test_q(int m) {
  Eigen::VectorXd q(m);
  for (int i = 0; i < m; ++i) q[i] = 0.3 * std::sin(1.0 + i);
  return q;
}

// The paper's arm (5 links, 9 virtual points, [x, y]) and Fig. 3's 7-link arm
// with 13 points and [x, y, phi].
VirtualArms problem(int which) {
  return which == 0 ? planar_problem(5, Task::planar_xy()) : planar_problem(7, Task::planar_xyphi());
}

void BM_Varm_KinematicsJacobianSolve(benchmark::State& state) {
  const VirtualArms arms = problem(static_cast<int>(state.range(0)));
  KinematicsData data(arms);
  VirtualArmSolver solver(arms.rows(), arms.dof());
  const Eigen::VectorXd q = test_q(arms.dof());
  const Eigen::VectorXd w = Eigen::VectorXd::Ones(arms.rows());
  const Eigen::VectorXd dx = Eigen::VectorXd::Constant(arms.rows(), 0.01);
  Eigen::VectorXd dq(arms.dof()), res(arms.rows());
  for (auto _ : state) {
    compute_kinematics(arms, q, data);
    solver.solve(data.jacobian, w, dx, dq, res);
    benchmark::DoNotOptimize(dq.data());
    benchmark::ClobberMemory();
  }
  state.SetLabel(std::to_string(arms.dof()) + " links, " + std::to_string(arms.num_points()) +
                 " points, " + std::to_string(arms.rows()) + " rows");
}
BENCHMARK(BM_Varm_KinematicsJacobianSolve)->Arg(0)->Arg(1);

void BM_Varm_ConcatenatedJacobian(benchmark::State& state) {
  const VirtualArms arms = problem(static_cast<int>(state.range(0)));
  KinematicsData data(arms);
  const Eigen::VectorXd q = test_q(arms.dof());
  for (auto _ : state) {
    compute_kinematics(arms, q, data);
    benchmark::DoNotOptimize(data.jacobian.data());
    benchmark::ClobberMemory();
  }
  state.SetLabel("all " + std::to_string(arms.num_points()) + " points");
}
BENCHMARK(BM_Varm_ConcatenatedJacobian)->Arg(0)->Arg(1);

void BM_Kdl_TipJacobian(benchmark::State& state) {
  const int links = state.range(0) == 0 ? 5 : 7;
  KDL::Chain chain;
  for (int k = 0; k < links; ++k)
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame(KDL::Vector(0.4, 0, 0))));
  KDL::ChainJntToJacSolver solver(chain);
  KDL::JntArray q(static_cast<unsigned>(links));
  const Eigen::VectorXd qe = test_q(links);
  for (int i = 0; i < links; ++i) q(static_cast<unsigned>(i)) = qe[i];
  KDL::Jacobian jac(static_cast<unsigned>(links));
  for (auto _ : state) {
    solver.JntToJac(q, jac);
    benchmark::DoNotOptimize(jac.data.data());
    benchmark::ClobberMemory();
  }
  state.SetLabel("tip only, " + std::to_string(links) + " links");
}
BENCHMARK(BM_Kdl_TipJacobian)->Arg(0)->Arg(1);

}  // namespace


