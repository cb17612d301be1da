// Kinematics + concatenated Jacobian + solve in one control step (issue 2's
// target: under 2 us on the paper's arm), on the paper's arm (5 links, 9
// virtual points, [x, y]) and Fig. 3's 7-link arm (13 points, [x, y, phi]).

#include "comparison.hpp"
#include "support/sample_arms.hpp"
#include "varm/kinematics/inverse_kinematics.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm::bench {
namespace {

void kinematics_jacobian_solve(benchmark::State& state, int links, const Task& task) {
  const VirtualArms arms(test::planar_arm(links, 0.4), test::paper_points(links), task);
  KinematicsData data(arms);
  VirtualArmSolver solver(arms.rows(), arms.dof());
  Eigen::VectorXd q(links);
  for (int i = 0; i < links; ++i) q[i] = 0.3 * std::sin(1.0 + i);
  const Eigen::VectorXd w = Eigen::VectorXd::Ones(arms.rows());
  const Eigen::VectorXd dx = Eigen::VectorXd::Constant(arms.rows(), 0.01);
  Eigen::VectorXd dq(arms.dof()), res(arms.rows());
  auto run = [&] {
    compute_kinematics(arms, q, data);
    solver.solve(data.jacobian, w, dx, dq, res);
    benchmark::DoNotOptimize(dq.data());
  };
  time_and_count(state, run);
  state.SetLabel(std::to_string(arms.rows()) + "x" + std::to_string(arms.dof()) + " J");
}

const bool kinematics_registered = [] {
  benchmark::RegisterBenchmark("control_step/paper_arm_5x9_xy", [](benchmark::State& s) {
    kinematics_jacobian_solve(s, 5, Task::planar_xy());
  });
  benchmark::RegisterBenchmark("control_step/fig3_arm_7x13_xyphi", [](benchmark::State& s) {
    kinematics_jacobian_solve(s, 7, Task::planar_xyphi());
  });
  return true;
}();

}  // namespace
}  // namespace varm::bench
