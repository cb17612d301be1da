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
#include "varm/kinematics/priority_solver.hpp"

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
  std::uniform_real_distribution<double> unit(-1.0, 1.0);  // not Eigen's Random: std::rand's state is the process's
  Eigen::VectorXd dx(arms.rows());
  for (Eigen::Index i = 0; i < dx.size(); ++i) dx[i] = 0.01 * unit(rng);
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

// The paper's five-link arm with its nine virtual points (J of 20 x 5), joint
// limits of +-1 rad and 64 random configurations and dX* that reach them in
// about half of the steps: the end-point at level 1, the virtual points at
// level 2, hard limits; against the one-level step of the same rows and against
// the recursive prioritised step by SVD pseudo-inverses (what one writes with
// Eigen alone), with the limits clamped.
struct LevelsProblem {
  std::vector<Eigen::MatrixXd> J;
  std::vector<Eigen::VectorXd> q, dx;
  std::vector<StepBounds> bounds;
  Eigen::VectorXd w;
  std::vector<int> levels;
  Chain chain;
};

LevelsProblem make_levels_problem() {
  std::vector<LinkSpec> links = test::paper_arm().links();
  for (LinkSpec& l : links) l.limits = JointLimits{-1.0, 1.0};
  LevelsProblem p{{}, {}, {}, {}, {}, {}, Chain(links)};
  VirtualArms arms(p.chain, test::paper_points(5), Task::planar_xy());
  KinematicsData data(arms);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.9, 0.9);
  for (int i = 0; i < 64; ++i) {
    Eigen::VectorXd q(5);
    for (int k = 0; k < 5; ++k) q[k] = u(rng);
    compute_kinematics(arms, q, data);
    p.J.push_back(data.jacobian);
    p.q.push_back(q);
    // From this problem's own generator, as above.
    Eigen::VectorXd dx(arms.rows());
    for (Eigen::Index r = 0; r < dx.size(); ++r) dx[r] = 0.05 * u(rng) / 0.9;
    p.dx.push_back(dx);
    StepBounds b;
    step_bounds(p.chain, q, std::numeric_limits<double>::infinity(), b);
    p.bounds.push_back(b);
  }
  p.w = Eigen::VectorXd::Ones(arms.rows());
  p.levels.assign(static_cast<size_t>(arms.rows()), 2);
  p.levels[static_cast<size_t>(arms.rows() - 2)] = p.levels[static_cast<size_t>(arms.rows() - 1)] = 1;
  return p;
}

void register_levels() {
  const std::string name = "ik_levels/planar/5x9";
  compare(name, "ours", [](benchmark::State& state) {
    const LevelsProblem p = make_levels_problem();
    PrioritySolver solver(5, p.levels);
    Eigen::VectorXd dq(5), dx(p.w.size());
    size_t i = 0;
    auto run = [&] {
      solver.solve(p.J[i], p.w, p.dx[i], Eigen::VectorXd(), &p.bounds[i], dq, dx);
      i = (i + 1) % p.J.size();
      benchmark::DoNotOptimize(dq.data());
    };
    time_and_count(state, run);
    // The share of the problems whose step reaches a bound: one pass over them.
    int limited = 0;
    for (size_t k = 0; k < p.J.size(); ++k) {
      const PriorityResult r = solver.solve(p.J[k], p.w, p.dx[k], Eigen::VectorXd(), &p.bounds[k], dq, dx);
      limited += r.saturated > 0 || r.scale < 1;
    }
    state.counters["limited"] = static_cast<double>(limited) / static_cast<double>(p.J.size());
  });
  compare(name, "one_level", [](benchmark::State& state) {
    const LevelsProblem p = make_levels_problem();
    VirtualArmSolver solver(p.w.size(), 5);
    Eigen::VectorXd dq(5), dx(p.w.size());
    size_t i = 0;
    auto run = [&] {
      solver.solve(p.J[i], p.w, p.dx[i], dq, dx);
      i = (i + 1) % p.J.size();
      benchmark::DoNotOptimize(dq.data());
    };
    time_and_count(state, run);
  });
  compare(name, "svd_recursive_clamped", [](benchmark::State& state) {
    const LevelsProblem p = make_levels_problem();
    const Eigen::Index r = p.w.size();
    size_t i = 0;
    Eigen::VectorXd dq(5);
    auto run = [&] {
      // dq1 = J1^+ dx1, dq = dq1 + (J2 N1)^+ (dx2 - J2 dq1), then clamped.
      const auto J1 = p.J[i].bottomRows(2), J2 = p.J[i].topRows(r - 2);
      Eigen::JacobiSVD<Eigen::MatrixXd> s1(J1, Eigen::ComputeThinU | Eigen::ComputeThinV);
      dq = s1.solve(p.dx[i].tail(2));
      Eigen::MatrixXd n1 = Eigen::MatrixXd::Identity(5, 5) - s1.solve(J1);
      Eigen::JacobiSVD<Eigen::MatrixXd> s2(J2 * n1, Eigen::ComputeThinU | Eigen::ComputeThinV);
      dq += s2.solve(p.dx[i].head(r - 2) - J2 * dq);
      dq = dq.cwiseMax(p.bounds[i].lower).cwiseMin(p.bounds[i].upper);
      i = (i + 1) % p.J.size();
      benchmark::DoNotOptimize(dq.data());
    };
    time_and_count(state, run);
  });
}

const bool ik_registered = [] {
  register_levels();
  for (bool planar : {true, false})
    for (int links : {5, 7, 20, 100}) register_concatenated(links, planar);
  for (int links : {5, 7, 20, 100}) register_tip_only(links);
  return true;
}();

}  // namespace
}  // namespace varm::bench
