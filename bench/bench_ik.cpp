// One inverse-kinematics step: varm's solver against KDL's velocity IK on the
// tip-only problem, and against SVD and complete orthogonal decomposition
// pseudo-inverses of W^1/2 J on the same concatenated problem.

#include <random>

#include <Eigen/QR>
#include <Eigen/SVD>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <kdl/chainiksolvervel_wdls.hpp>

#include "comparison.hpp"
#include "support/kdl_chain.hpp"
#include "support/sample_arms.hpp"
#include "varm/kinematics/inverse_kinematics.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm::bench {
namespace {

struct IkProblem {
  VirtualArms arms;
  Eigen::VectorXd q, w, dx;
  Eigen::MatrixXd J;
};

IkProblem make_ik_problem(int links, bool planar, bool tip_only) {
  std::mt19937 rng(static_cast<unsigned>(links) * 7 + planar + 2 * tip_only);
  Chain chain = planar ? test::planar_arm(links, 2.0 / links) : [&] {
    std::vector<LinkSpec> specs = test::random_chain(rng, links, false).links();
    for (LinkSpec& s : specs) s.joint = JointType::Revolute;
    return Chain(specs);
  }();
  Task task = planar ? Task::planar_xy() : Task::spatial_full();
  std::vector<PointSpec> pts = tip_only ? std::vector<PointSpec>{} : test::paper_points(links);
  VirtualArms arms(std::move(chain), pts, std::move(task));
  const Eigen::VectorXd q = test::random_q(rng, links, 0.5);
  KinematicsData data(arms);
  compute_kinematics(arms, q, data);
  std::uniform_real_distribution<double> u(0.5, 2.0);
  Eigen::VectorXd w(arms.rows());
  for (Eigen::Index i = 0; i < w.size(); ++i) w[i] = u(rng);
  const Eigen::VectorXd dx = 0.01 * Eigen::VectorXd::Random(arms.rows());
  return {std::move(arms), q, w, dx, data.jacobian};
}

std::string size_name(int links) {
  return std::to_string(links) + "x" + std::to_string(2 * links - 1);
}

// The concatenated problem: the solve alone, J given.
void register_concatenated(int links, bool planar) {
  const std::string name =
      std::string("ik_step/") + (planar ? "planar" : "spatial") + "/" + size_name(links);
  compare(name, "ours", [=](benchmark::State& state) {
    const IkProblem p = make_ik_problem(links, planar, false);
    VirtualArmSolver solver(p.J.rows(), p.J.cols());
    Eigen::VectorXd dq(p.J.cols()), res(p.J.rows());
    for (auto _ : state) {
      solver.solve(p.J, p.w, p.dx, dq, res);
      benchmark::DoNotOptimize(dq.data());
      benchmark::ClobberMemory();
    }
    count_allocations(state, [&] { solver.solve(p.J, p.w, p.dx, dq, res); });
    state.SetLabel(std::to_string(p.J.rows()) + "x" + std::to_string(p.J.cols()));
  });
  auto pinv_peer = [=](const char* who, auto make_decomposition) {
    compare(name, who, [=](benchmark::State& state) {
      const IkProblem p = make_ik_problem(links, planar, false);
      const Eigen::VectorXd s = p.w.cwiseSqrt();
      Eigen::MatrixXd a(p.J.rows(), p.J.cols());
      Eigen::VectorXd b(p.J.rows()), dq(p.J.cols());
      auto dec = make_decomposition(p.J.rows(), p.J.cols());
      auto run = [&] {
        a.noalias() = s.asDiagonal() * p.J;
        b = s.cwiseProduct(p.dx);
        dec.compute(a);
        dq = dec.solve(b);
        benchmark::DoNotOptimize(dq.data());
      };
      for (auto _ : state) {
        run();
        benchmark::ClobberMemory();
      }
      count_allocations(state, run);
    });
  };
  pinv_peer("eigen_jacobisvd", [](Eigen::Index r, Eigen::Index c) {
    return Eigen::JacobiSVD<Eigen::MatrixXd>(r, c, Eigen::ComputeThinU | Eigen::ComputeThinV);
  });
  pinv_peer("eigen_bdcsvd", [](Eigen::Index r, Eigen::Index c) {
    return Eigen::BDCSVD<Eigen::MatrixXd>(r, c, Eigen::ComputeThinU | Eigen::ComputeThinV);
  });
  pinv_peer("eigen_cod", [](Eigen::Index r, Eigen::Index c) {
    return Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(r, c);
  });
}

// The tip-only problem as KDL users solve it: Jacobian + velocity IK (6 x m).
KDL::Twist twist_of(const Eigen::VectorXd& dx) {
  return KDL::Twist(KDL::Vector(dx[0], dx[1], dx[2]), KDL::Vector(dx[3], dx[4], dx[5]));
}

// One KDL velocity IK step of the tip-only problem.
template <class Solver>
void kdl_tip_step(benchmark::State& state, int links) {
  const IkProblem p = make_ik_problem(links, false, true);
  const KDL::Chain chain = test::to_kdl(p.arms.chain());
  Solver solver(chain);
  const KDL::JntArray q = test::to_kdl_joints(p.q);
  KDL::JntArray qdot(static_cast<unsigned>(links));
  const KDL::Twist t = twist_of(p.dx);
  auto run = [&] {
    solver.CartToJnt(q, t, qdot);
    benchmark::DoNotOptimize(qdot.data.data());
  };
  time_and_count(state, run);
}

void register_tip_only(int links) {
  const std::string name = "ik_tip/spatial/" + std::to_string(links);
  compare(name, "ours", [=](benchmark::State& state) {
    const IkProblem p = make_ik_problem(links, false, true);
    KinematicsData data(p.arms);
    VirtualArmSolver solver(p.arms.rows(), p.arms.dof());
    const Eigen::VectorXd w = Eigen::VectorXd::Ones(p.arms.rows());
    Eigen::VectorXd dq(p.arms.dof()), res(p.arms.rows());
    auto run = [&] {
      compute_kinematics(p.arms, p.q, data);
      solver.solve(data.jacobian, w, p.dx, dq, res);
      benchmark::DoNotOptimize(dq.data());
    };
    time_and_count(state, run);
  });
  compare(name, "kdl_pinv", [=](benchmark::State& state) {
    kdl_tip_step<KDL::ChainIkSolverVel_pinv>(state, links);
  });
  // KDL 1.5's wdls solver fails an Eigen block assertion on chains of fewer than 6 joints.
  if (links < 6) return;
  compare(name, "kdl_wdls", [=](benchmark::State& state) {
    kdl_tip_step<KDL::ChainIkSolverVel_wdls>(state, links);
  });
}

const bool ik_registered = [] {
  for (bool planar : {true, false})
    for (int links : {5, 7, 20, 100}) register_concatenated(links, planar);
  for (int links : {5, 7, 20, 100}) register_tip_only(links);
  return true;
}();

}  // namespace
}  // namespace varm::bench
